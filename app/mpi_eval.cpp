// `s2sim eval --mpi`: the only file that sees MPI (OpenMPI's headers and library), so builds
// without S2SIM_WITH_MPI compile mpi_eval_disabled.cpp instead.

#include "mpi_eval.h"

#include <exception>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

// The C API only: OpenMPI's deprecated C++ bindings would need libmpi_cxx.
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>

#include <s2sim/eval/run_merge.h>
#include <s2sim/sim/input_error.h>

namespace s2sim::app {
namespace {

// MPI_Finalize on every way out, so mpirun sees the rank end cleanly also after an error.
class MpiSession {
 public:
  MpiSession() { MPI_Init(nullptr, nullptr); }
  ~MpiSession() { MPI_Finalize(); }
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
};

}  // namespace

bool mpi_available() {
  return true;
}

void run_mpi_eval(eval::EvaluationOptions o) {
  MpiSession session;
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const std::string out = o.run_dir;
  const std::string who = "--mpi rank " + std::to_string(rank) + " of " + std::to_string(size);
  o.shard = {static_cast<std::size_t>(rank), static_cast<std::size_t>(size)};
  o.run_dir = (std::filesystem::path(out) / "parts" / std::to_string(rank)).string();
  // One progress display is readable; N interleaved ones are not.
  if (rank > 0 && o.progress == eval::ProgressDisplay::kAuto) {
    o.progress = eval::ProgressDisplay::kNone;
  }

  // Every rank reaches the reduction, also after an error, so none waits forever for another.
  int status = 0;
  std::string message;
  try {
    eval::run_evaluation(o);
  } catch (const InputError& e) {
    status = 2;
    message = e.what();
  } catch (const std::exception& e) {
    status = 1;
    message = e.what();
  }
  int worst = 0;
  MPI_Allreduce(&status, &worst, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  if (status == 2) throw InputError(who + ": " + message);
  if (status == 1) throw std::runtime_error(who + ": " + message);
  if (worst != 0) {
    throw InputError(who + ": another rank failed (its own message names it); nothing merged. " +
                     "Finished parts in " + out + "/parts are kept: --resume continues them");
  }
  if (rank != 0) return;

  std::vector<std::string> parts;
  for (int r = 0; r < size; ++r) {
    parts.push_back((std::filesystem::path(out) / "parts" / std::to_string(r)).string());
  }
  const eval::EvaluationResult result = eval::merge_run_parts(parts, out);
  std::cout << result.table << "run folder: " << out << " (merged from " << size << " MPI ranks)\n";
  const std::size_t invalid = result.summary["invalid"].get<std::size_t>();
  if (invalid > 0) {
    std::cout << invalid << " invalid scenes (reasons in " << out << "/summary.json)\n";
  }
}

}  // namespace s2sim::app
