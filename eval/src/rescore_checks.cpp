#include <filesystem>

#include <s2sim/eval/open_loop.h>
#include <s2sim/eval/run_folder.h>
#include <s2sim/sim/input_error.h>

namespace s2sim::eval {

void check_rescore_folders(const std::string& run_dir, const std::string& out_dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::equivalent(out_dir, run_dir, ec) && !ec) {
    throw InputError("--out " + out_dir + ": is the run folder " + run_dir +
                     " itself (its scores.csv belongs to the scorer its manifest names); "
                     "give another folder, default RUN/rescore-<scorer>");
  }
  if (fs::exists(fs::path(out_dir) / "manifest.json", ec)) {
    throw InputError("--out " + out_dir +
                     ": is a run folder (it has a manifest.json); give "
                     "another folder, default RUN/rescore-<scorer>");
  }
  const RunFolder run = read_run_folder(run_dir);
  const auto trajectories = read_run_trajectories(run);
  const std::string file = (fs::path(run_dir) / "trajectories.json").string();
  const std::string counts = " (" + std::to_string(run.rows.size()) + " scenes in scores.csv, " +
                             std::to_string(trajectories.size()) + " in trajectories.json)";
  for (const RunRow& row : run.rows) {
    if (!trajectories.contains(row.token)) {
      throw InputError(file + ": no trajectory for scene " + row.token + " of the run" + counts);
    }
  }
  for (const auto& [token, trajectory] : trajectories) {
    if (run.row_index(token) == std::string::npos) {
      throw InputError(file + ": scene " + token + " is not a scene of the run" + counts);
    }
  }
}

}  // namespace s2sim::eval
