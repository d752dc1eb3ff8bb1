// `s2sim eval --mpi` in a build without MPI (S2SIM_WITH_MPI=OFF or no OpenMPI found).

#include <s2sim/sim/input_error.h>

#include "mpi_eval.h"

namespace s2sim::app {

bool mpi_available() {
  return false;
}

void run_mpi_eval(eval::EvaluationOptions) {
  throw InputError(
      "--mpi: this s2sim was built without MPI (install libopenmpi-dev and configure with "
      "-DS2SIM_WITH_MPI=ON); --shard I/N and s2sim merge work without it");
}

}  // namespace s2sim::app
