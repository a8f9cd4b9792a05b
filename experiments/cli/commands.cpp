#include "experiments/cli/commands.hpp"

#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "common/error.hpp"
#include "common/simd.hpp"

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

// Prints "forage: KIND: MESSAGE" on stderr as one line; returns the exit status to give.
int report(const char* kind, std::string_view message, int status) {
  std::fprintf(stderr, "forage: %s: %s\n", kind, one_line(message).c_str());
  return status;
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
  add_stats_command(app);
  // CLI11 would only say "a subcommand is required" for a mistyped one.
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands({})) names.push_back(sub->get_name());
  if (argc > 1 && argv[1][0] != '-' &&
      std::find(names.begin(), names.end(), argv[1]) == names.end()) {
    return report(
        "error",
        fmt::format("unknown command '{}' (expected one of: {})", argv[1], fmt::join(names, ", ")),
        2);
  }
  try {
    // A bad FORAGE_SIMD is refused before any command writes a file.
    simd_target();
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return report("error", e.what(), 2);
  } catch (const UserError& e) {
    return report("error", e.what(), 2);
  } catch (const std::exception& e) {
    return report("internal error", e.what(), 1);
  }
  return 0;
}

}  // namespace forage::cli
