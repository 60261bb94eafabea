// Whether the program runs as a rank of an MPI job; compiled with and without MPI support.
#include <cstdlib>
#include <iostream>

#include "app/mpi_farm.h"

namespace swarmbt::app {

bool launchedByMpi() {
  // Open MPI's mpirun, and PMI/PMIx launchers (MPICH's mpiexec, Slurm's srun).
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(name)) return true;
  return false;
}

int launcherRank() {
  for (const char* name : {"OMPI_COMM_WORLD_RANK", "PMI_RANK", "PMIX_RANK"})
    if (const char* value = std::getenv(name)) {
      char* end = nullptr;
      const long rank = std::strtol(value, &end, 10);
      return (end != value && *end == '\0' && rank >= 0 && rank < 1'000'000) ? static_cast<int>(rank) : -1;
    }
  return -1;
}

bool builtWithMpi() {
#ifdef SWARMBT_WITH_MPI
  return true;
#else
  return false;
#endif
}

#ifndef SWARMBT_WITH_MPI
// Without MPI no rank is ever started, so serveEvolution is never called.
int serveEvolution(MpiSession*, int) { return 1; }

int runAsMpiRank(const std::string& what, const std::function<int(MpiSession*)>&, const std::function<int(MpiSession*)>&,
                 const std::string&) {
  std::cerr << "swarmbt " << what
            << ": started by an MPI launcher, but this swarmbt was built without MPI (install libopenmpi-dev and "
               "build again: README, \"Running on a cluster\")\n";
  return 1;
}
#endif

}  // namespace swarmbt::app
