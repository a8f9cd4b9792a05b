#pragma once
// Running under MPI: `mpirun -np K forage evolve ...` starts K copies of the program. Rank 0 runs
// the command as usual (the algorithm, checkpoints, files); every other rank only serves
// evaluations for rank 0's MPI backend until rank 0 is done. Without mpirun nothing changes.
#include <memory>

#include "common/evaluation.hpp"

namespace forage {

// Whether this process was started by mpirun or srun (from the environment they set).
bool launched_by_mpirun();

// Whether this build has the MPI backend (OpenMPI was found at configure time).
bool mpi_built();

// Runs `command(argc, argv)` and returns its exit status. Under mpirun, initialises MPI first;
// ranks other than 0 serve evaluations instead and return 0 when rank 0 finishes. Job kinds
// must be registered before the call (workers receive work for any of them).
int run_mpi_aware(int argc, char** argv, int (*command)(int, char**));

// True on rank 0 of an MPI job: make_backend then spreads work over the ranks.
bool mpi_active();

// The MPI backend: rank 0 and every worker rank evaluate with their threads (0: the rank's
// share of its node's cores). Only valid when mpi_active().
std::unique_ptr<EvaluationBackend> make_mpi_backend(int requested_threads);

}  // namespace forage
