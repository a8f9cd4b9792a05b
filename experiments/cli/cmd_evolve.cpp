// forage evolve: the parent of the tuning commands, one subcommand per algorithm
// (`forage evolve cpfa ...`; cmd_evolve_<algorithm>.cpp each add their own).
#include "experiments/cli/commands.hpp"

namespace forage::cli {

void add_evolve_command(CLI::App& app) {
  CLI::App* evolve = app.add_subcommand("evolve", "Evolve or tune an algorithm's parameters");
  evolve->require_subcommand(1);
  add_evolve_cpfa_command(*evolve);
  add_evolve_neatfa_command(*evolve);
}

}  // namespace forage::cli
