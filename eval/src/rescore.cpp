// `s2sim rescore`: a finished open-loop run's trajectories scored again with another scorer.

#include <chrono>
#include <filesystem>
#include <map>
#include <optional>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <s2sim/eval/open_loop.h>
#include <s2sim/eval/progress_meter.h>
#include <s2sim/scenarios/scene_store.h>
#include <s2sim/sim/input_error.h>
#include <s2sim/sim/json_input.h>

#include "open_loop_scene.h"

namespace s2sim::eval {

namespace fs = std::filesystem;
using scoring::ScoringMode;

EvaluationResult rescore_run(const std::string& run_dir, ScoringMode mode,
                             const std::string& out_dir, int jobs_option, ProgressDisplay progress,
                             const std::string& reference_cache_dir) {
  const auto wall_start = std::chrono::steady_clock::now();
  const fs::path dir(run_dir);
  const nlohmann::json manifest = json_input::parse_file((dir / "manifest.json").string());
  const std::string manifest_file = (dir / "manifest.json").string();
  const nlohmann::json& split = json_input::field(manifest, "split", manifest_file);
  const std::string store_path = json_input::string_value(
      json_input::field(split, "store", manifest_file + ".split"), manifest_file + ".split.store");
  const std::string label = json_input::string_value(
      json_input::field(split, "label", manifest_file + ".split"), manifest_file + ".split.label");
  const std::string policy_name = json_input::string_value(
      json_input::field(json_input::field(manifest, "policy", manifest_file), "name",
                        manifest_file + ".policy"),
      manifest_file + ".policy.name");
  const nlohmann::json& sampling_json =
      json_input::field(manifest, "trajectory_sampling", manifest_file);
  TrajectorySampling sampling;
  sampling.num_poses = static_cast<int>(json_input::finite_number(
      json_input::field(sampling_json, "num_poses", manifest_file), "num_poses"));
  sampling.interval_s = json_input::finite_number(
      json_input::field(sampling_json, "interval_s", manifest_file), "interval_s");

  const scenarios::SceneStore store = scenarios::SceneStore::open(store_path);
  store.verify_split_hash();
  const std::string expected_hash = json_input::string_value(
      json_input::field(split, "hash", manifest_file + ".split"), manifest_file + ".split.hash");
  if (store.metadata().split_hash != expected_hash) {
    throw InputError(store_path + ": the split changed since " + run_dir + " was made (hash " +
                     store.metadata().split_hash + ", run has " + expected_hash + ")");
  }
  const std::string traj_file = (dir / "trajectories.json").string();
  const nlohmann::json trajectories = json_input::parse_file(traj_file);
  std::map<std::string, SceneResult> stored;
  const auto& list = json_input::array_value(
      json_input::field(trajectories, "trajectories", traj_file), traj_file + ".trajectories");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string where = traj_file + ".trajectories[" + std::to_string(i) + "]";
    SceneResult r;
    r.token =
        json_input::string_value(json_input::field(list[i], "token", where), where + ".token");
    r.interval_s = json_input::finite_number(json_input::field(list[i], "interval_s", where),
                                             where + ".interval_s");
    r.poses = json_input::pose_list(json_input::field(list[i], "poses", where), where + ".poses");
    if (r.poses.empty()) r.reason = "the run has no trajectory for this scene";
    stored[r.token] = std::move(r);
  }
  std::vector<scenarios::SceneSummary> scenes;
  for (auto& s : store.list()) {
    if (stored.count(s.token)) scenes.push_back(std::move(s));
  }
  const int jobs = effective_jobs(jobs_option);
  scoring::SceneMaps maps;
  const SceneMapTable maps_by_name = load_maps(maps, scenes, jobs);
  SceneEvaluation rescoring{store, maps_by_name, mode, sampling, nullptr};
  std::optional<scoring::ReferenceCache> references;
  if (!reference_cache_dir.empty()) {
    references.emplace(reference_cache_dir,
                       scoring::reference_key(store.metadata().split_hash, maps_by_name.loaded,
                                              scoring::scorer_version(mode)));
    rescoring.references = &*references;
  }
  EvaluationResult result;
  result.scenes.resize(scenes.size());
  ProgressMeter meter("rescore " + label, scenes.size(), progress_style(progress));
  tbb::task_arena arena(jobs);
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, scenes.size(), [&](std::size_t i) {
      result.scenes[i] = rescoring.run(scenes[i], &stored.at(scenes[i].token));
      meter.advance();
    });
  });
  meter.finish();
  if (mode == ScoringMode::kNavsimV2) apply_two_frame_comfort(result.scenes);
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  fs::create_directories(out_dir);
  RunTableLayout layout = open_loop_layout(policy_name, mode);
  layout.split_label = label;
  std::vector<SceneRow> rows;
  rows.reserve(result.scenes.size());
  for (const SceneResult& r : result.scenes) rows.push_back(scene_row(r, mode));
  RunTables tables = write_run_tables(out_dir, layout, rows, 0, result.wall_seconds, jobs,
                                      /*with_trajectories=*/false);
  result.summary = std::move(tables.summary);
  result.table = std::move(tables.table);
  // After the scores: a cache that cannot be written fails the command but loses no result.
  if (references) references->save();
  return result;
}

}  // namespace s2sim::eval
