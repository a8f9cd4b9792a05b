#include "experiments/cli/commands.hpp"

#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "common/error.hpp"

namespace forage::cli {
namespace {

// A message as one printable line: messages quote parts of the input (a key, a value), and a
// newline or a terminal escape code in a hostile file must not reach the terminal as such.
std::string one_line(std::string_view message) {
  std::string out(message);
  for (char& c : out) {
    if (c == '\n' || c == '\r' || c == '\t') {
      c = ' ';
    } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      c = '?';
    }
  }
  return out;
}

}  // namespace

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
  add_experiment_command(app);
  add_plot_command(app);
  add_view_command(app);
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
    std::fprintf(stderr, "forage: error: %s\n", one_line(e.what()).c_str());
    return 2;
  } catch (const UserError& e) {
    std::fprintf(stderr, "forage: error: %s\n", one_line(e.what()).c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "forage: internal error: %s\n", one_line(e.what()).c_str());
    return 1;
  }
  return 0;
}

}  // namespace forage::cli
