#include "common/mpi.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/runner/experiment_runner.hpp"

int main(int argc, char** argv) {
  forage::register_job_kinds();
  return forage::run_mpi_aware(argc, argv, forage::cli::run_command_line);
}
