// Replaced by the NEAT library's cmd_neat.cpp when it lands.
#include "experiments/cli/commands.hpp"
namespace forage::cli {
void add_neat_command(CLI::App&) {}
}  // namespace forage::cli
