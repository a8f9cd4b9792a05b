#include "experiments/cli/commands.hpp"

#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "common/error.hpp"

namespace forage::cli {

int run_command_line(int argc, char** argv) {
  CLI::App app{"forage: a benchmark suite for swarm-robot foraging algorithms (CPFA, DDSA, NeatFA)",
               "forage"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Print help for every subcommand");
  add_run_command(app);
  add_bench_command(app);
  add_compare_command(app);
  add_neat_command(app);
  add_evolve_command(app);
  // CLI11 would only say "a subcommand is required" for a mistyped one.
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands({})) names.push_back(sub->get_name());
  if (argc > 1 && argv[1][0] != '-' &&
      std::find(names.begin(), names.end(), argv[1]) == names.end()) {
    std::fprintf(stderr, "forage: error: unknown command '%s' (expected one of: %s)\n", argv[1],
                 fmt::format("{}", fmt::join(names, ", ")).c_str());
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "forage: error: %s\n", e.what());
    return 2;
  } catch (const UserError& e) {
    std::fprintf(stderr, "forage: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "forage: internal error: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace forage::cli
