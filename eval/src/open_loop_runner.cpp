// The open-loop mode as a SceneRunner: the policy and its sensors, one plan per scene rolled out
// against the logged world and scored; the run folder (fill_run_folder.cpp) does the rest.

#include <memory>
#include <optional>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <s2sim/eval/open_loop.h>
#include <s2sim/policy/observation_builder.h>
#include <s2sim/sim/input_error.h>

#include "open_loop_scene.h"
#include "policy_setup.h"
#include "scene_result_json.h"
#include "sensor_setup.h"

namespace s2sim::eval {
namespace {

using nlohmann::ordered_json;
using scoring::ScoringMode;

class OpenLoopRunner final : public SceneRunner {
 public:
  explicit OpenLoopRunner(const EvaluationOptions& o) : o_(o) {}

  void open(const scenarios::SceneStore& store,
            const std::vector<scenarios::SceneSummary>& scenes) override {
    store_ = &store;
    scenes_ = &scenes;
    setup_ = policy_setup(o_);
    policy_ = std::make_unique<policy::GuardedPolicy>(setup_.factory, o_.plan_timeout_s);
    if (const std::string missing = policy::unsupported_inputs(policy_->info().inputs);
        !missing.empty()) {
      throw InputError("policy '" + policy_->info().name + "' " + missing);
    }
    sensors_ = sensor_setup(o_.rig, o_.distortion, policy_->info());
    results_.resize(scenes.size());
  }

  ordered_json scorer_manifest() const override { return eval::scorer_manifest(o_.mode); }

  ordered_json manifest_sections() const override {
    const policy::PolicyInfo& info = policy_->info();
    ordered_json m;
    m["policy"] = policy_manifest(o_.policy, setup_, info);
    m["trajectory_sampling"] = {{"num_poses", o_.sampling.num_poses},
                                {"interval_s", o_.sampling.interval_s}};
    m["plan_timeout_s"] = o_.plan_timeout_s;
    m["seed"] = o_.seed;
    // Only runs with sensors have this section, so runs without keep their manifests.
    if (!sensors_.request.empty()) m["sensors"] = sensors_manifest(sensors_);
    return m;
  }

  void comparable_manifests(ordered_json& run, ordered_json& now) const override {
    ignore_isolation(run, now);
  }

  RunTableLayout layout() const override { return open_loop_layout(policy_->info().name, o_.mode); }

  void start(int jobs, const RunLog& log) override {
    setup_.events->attach(log);
    maps_by_name_ = load_maps(maps_, *scenes_, jobs, &log);
    evaluation_.emplace(SceneEvaluation{*store_, maps_by_name_, o_.mode, o_.sampling, policy_.get(),
                                        &sensors_, std::filesystem::path(o_.run_dir) / "aux"});
  }

  SceneOutcome run_scene(std::size_t i) override {
    SceneResult r = evaluation_->run((*scenes_)[i], nullptr);
    SceneOutcome out{scene_row(r, o_.mode), scene_result_json(r)};
    results_[i] = std::move(r);
    return out;
  }

  JournalKey check_journal_entry(const nlohmann::json& entry,
                                 const std::string& where) const override {
    const SceneResult r = parse_scene_result(entry, where);
    return {r.token, r.lost};
  }

  SceneRow resume_scene(std::size_t i, const nlohmann::json& entry,
                        const std::string& where) override {
    const scenarios::SceneSummary& s = (*scenes_)[i];
    SceneResult r = parse_scene_result(entry, where);
    r.log_name = s.log_name;
    r.ego_vehicle_id = s.ego_vehicle_id;
    r.map_name = s.map_name;
    r.t0_us = s.t0_us;
    r.command = s.driving_command;
    results_[i] = std::move(r);
    return scene_row(results_[i], o_.mode);
  }

  void finish(std::vector<SceneRow>& rows, int jobs) override {
    if (o_.mode != ScoringMode::kNavsimV2) return;
    // EC needs both scenes' simulated states; re-simulate the journal's (deterministic).
    const SceneEvaluation rescoring{*store_, maps_by_name_, o_.mode, o_.sampling, nullptr};
    const std::vector<std::size_t> needed = scenes_needing_states(results_);
    tbb::task_arena arena(jobs);
    arena.execute([&] {
      tbb::parallel_for(std::size_t{0}, needed.size(), [&](std::size_t k) {
        const std::size_t i = needed[k];
        SceneResult again = rescoring.run((*scenes_)[i], &results_[i]);
        results_[i].simulated = std::move(again.simulated);
      });
    });
    apply_two_frame_comfort(results_);
    for (std::size_t i = 0; i < rows.size(); ++i) rows[i] = scene_row(results_[i], o_.mode);
  }

  std::vector<SceneResult> take_results() { return std::move(results_); }

 private:
  const EvaluationOptions& o_;
  const scenarios::SceneStore* store_ = nullptr;
  const std::vector<scenarios::SceneSummary>* scenes_ = nullptr;
  PolicySetup setup_;
  std::unique_ptr<policy::GuardedPolicy> policy_;
  SensorSetup sensors_;
  scoring::SceneMaps maps_;
  SceneMapTable maps_by_name_;
  std::optional<SceneEvaluation> evaluation_;
  std::vector<SceneResult> results_;
};

RunFolderOptions run_folder_options(const EvaluationOptions& o) {
  RunFolderOptions f;
  f.store_path = o.store_path;
  f.split_label = o.split_label;
  f.run_dir = o.run_dir;
  f.resume = o.resume;
  f.tokens = o.tokens;
  f.limit = o.limit;
  f.shard = o.shard;
  f.jobs = o.jobs;
  f.progress = o.progress;
  return f;
}

std::vector<SceneRow> scene_rows(const std::vector<SceneResult>& scenes, ScoringMode mode) {
  std::vector<SceneRow> rows;
  rows.reserve(scenes.size());
  for (const SceneResult& r : scenes) rows.push_back(scene_row(r, mode));
  return rows;
}

}  // namespace

std::string summary_table(const std::string& split, const std::string& policy, ScoringMode mode,
                          const std::vector<SceneResult>& scenes, double wall_seconds) {
  RunTableLayout layout = open_loop_layout(policy, mode);
  layout.split_label = split;
  return run_summary_table(layout, scene_rows(scenes, mode), wall_seconds);
}

void write_run_results(const std::string& run_dir, const std::string& split_label,
                       const std::string& policy_name, ScoringMode mode, int jobs,
                       EvaluationResult& result) {
  RunTableLayout layout = open_loop_layout(policy_name, mode);
  layout.split_label = split_label;
  RunTables tables = write_run_tables(run_dir, layout, scene_rows(result.scenes, mode),
                                      result.resumed, result.wall_seconds, jobs);
  result.summary = std::move(tables.summary);
  result.table = std::move(tables.table);
}

EvaluationResult run_evaluation(const EvaluationOptions& o) {
  OpenLoopRunner runner(o);
  RunFolderResult run = fill_run_folder(run_folder_options(o), runner);
  EvaluationResult result;
  result.scenes = runner.take_results();
  result.resumed = run.resumed;
  result.wall_seconds = run.wall_seconds;
  result.summary = std::move(run.summary);
  result.table = std::move(run.table);
  return result;
}

}  // namespace s2sim::eval
