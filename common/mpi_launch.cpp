#include <cstdlib>

#include "common/mpi.hpp"

namespace forage {

bool launched_by_mpirun() {
  // OpenMPI's mpirun sets OMPI_*; Slurm's srun sets PMIX_* or PMI_* depending on its plugin.
  return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMIX_RANK") || std::getenv("PMI_RANK");
}

}  // namespace forage
