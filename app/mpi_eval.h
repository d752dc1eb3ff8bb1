#pragma once

#include <s2sim/eval/open_loop.h>

namespace s2sim::app {

// `s2sim eval --mpi` under mpirun: rank r of N evaluates shard r/N into
// <run_dir>/parts/<r> (a resumable part folder), then rank 0 merges the parts into run_dir and
// prints the table. Without MPI support built in, throws InputError saying so.
void run_mpi_eval(eval::EvaluationOptions options);

// Whether this build has MPI (S2SIM_WITH_MPI).
bool mpi_available();

}  // namespace s2sim::app
