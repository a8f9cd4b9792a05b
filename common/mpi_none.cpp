// The MPI entry points of a build without OpenMPI: everything runs in this process, and a run
// under mpirun is refused (K copies would each run the whole command and race on its files).
#include <cstdio>
#include <stdexcept>

#include "common/mpi.hpp"

namespace forage {

bool mpi_built() {
  return false;
}

bool mpi_active() {
  return false;
}

int run_mpi_aware(int argc, char** argv, int (*command)(int, char**)) {
  if (launched_by_mpirun()) {
    std::fprintf(stderr,
                 "forage: error: started by mpirun, but this forage was built without MPI "
                 "(install libopenmpi-dev, e.g. with scripts/bootstrap, and rebuild)\n");
    return 2;
  }
  return command(argc, argv);
}

std::unique_ptr<EvaluationBackend> make_mpi_backend(int) {
  throw std::logic_error("make_mpi_backend: this build has no MPI");
}

}  // namespace forage
