#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <s2sim/eval/fill_run_folder.h>
#include <s2sim/eval/shard.h>
#include <s2sim/policy/guarded_policy.h>
#include <s2sim/policy/plan_validation.h>
#include <s2sim/scenarios/scene.h>
#include <s2sim/scoring/aggregation.h>
#include <s2sim/scoring/score_columns.h>

namespace s2sim::eval {

using policy::TrajectorySampling;

// The open-loop mode (NAVSIM's): every scene is one plan, rolled out against the logged world and
// scored. One `s2sim eval` run. Everything that changes the numbers is recorded in the run's
// manifest and must match when a run is resumed.
struct EvaluationOptions {
  std::string store_path;   // the split's .sqlite scene store
  std::string split_label;  // the name the user gave (manifest, table)
  // A built-in name, a plugin path, or "remote:unix:PATH" / "remote:tcp:HOST:PORT" (a running
  // server; with policy_server, where the started server listens; "remote" alone: anywhere).
  std::string policy;
  std::vector<std::string> policy_config;  // "key=value" entries
  scoring::ScoringMode mode = scoring::ScoringMode::kNavsimV1;
  int jobs = 0;  // threads; 0 = one per core
  std::string run_dir;
  bool resume = false;
  std::vector<std::string> tokens;  // only these scenes (split order kept); empty = all
  std::size_t limit = 0;            // only the first N scenes of the split; 0 = all
  // Only this shard of the selection (`--shard I/N`, eval/shard.h); the run folder is then one
  // part for `s2sim merge`. A shard may hold no scenes.
  Shard shard = {};
  double plan_timeout_s = 60.0;  // <= 0: no watchdog
  TrajectorySampling sampling;
  std::uint64_t seed = 0;  // recorded in the manifest; the evaluation itself draws no randomness
  // Sensors, used only when the policy asks for cameras or LiDAR: the camera rig (a bundled name
  // or a YAML path) and whether images carry the rig's lens distortion.
  std::string rig = "nuplan";
  bool distortion = false;
  ProgressDisplay progress = ProgressDisplay::kAuto;
  // Remote policies (docs/protocol.md). policy_server: the command that starts the server, which
  // s2sim supervises. isolate: run the built-in or plugin in a child `s2sim policy-host` process.
  std::string policy_server;
  bool isolate = false;
  std::string policy_host_program;  // the s2sim binary for --isolate; "" = /proc/self/exe
  int policy_restarts = 3;
  double batch_wait_ms = 2.0;
  double server_start_timeout_s = 120.0;
  bool allow_non_loopback = false;
};

// The outcome for one scene.
struct SceneResult {
  std::string token;
  std::string log_name;
  std::string ego_vehicle_id;  // with log_name, the sequence EC pairs scenes within
  std::string map_name;
  std::int64_t t0_us = 0;
  scenarios::DrivingCommand command = scenarios::DrivingCommand::kUnknown;
  bool valid = false;
  std::string reason;  // why the scene is invalid
  bool lost = false;   // the policy could not be asked (PolicyUnavailable): --resume retries it
  std::vector<sim::Pose2> poses;  // the submitted trajectory (empty if the policy gave none)
  double interval_s = 0.0;
  scoring::SubScores scores;  // the mode's row (v2: after the human filter)
  std::vector<std::string> human_filtered;
  double plan_seconds = 0.0;
  std::vector<sim::EgoState> simulated;  // v2 EC only; not persisted
};

struct EvaluationResult {
  std::vector<SceneResult> scenes;  // split order
  std::size_t resumed = 0;          // scenes taken from an interrupted run's journal
  double wall_seconds = 0.0;
  nlohmann::ordered_json summary;  // what summary.json holds
  std::string table;               // the printed summary table
};

// Evaluates a policy on a split and writes the run folder (docs/user_guide.md, "Run folders"):
// manifest.json first, then one journal line per finished scene, and at the end scores.csv,
// trajectories.json, summary.json and run.log, each written atomically. With `resume`, scenes in
// the journal of an interrupted run with the same manifest are not recomputed; the final files
// are byte-identical to an uninterrupted run's and independent of `jobs`.
// Throws InputError for a bad split, policy, selection or a run folder that does not match.
EvaluationResult run_evaluation(const EvaluationOptions& options);

// Re-scores a finished run's trajectories with another scorer mode (`s2sim rescore`), writing
// scores.csv and summary.json of the new mode into `out_dir`. With `reference_cache_dir`,
// PDM-Closed's references are taken from (and added to) a scoring::ReferenceCache there: the
// same files, fewer plans.
EvaluationResult rescore_run(const std::string& run_dir, scoring::ScoringMode mode,
                             const std::string& out_dir, int jobs,
                             ProgressDisplay progress = ProgressDisplay::kAuto,
                             const std::string& reference_cache_dir = {});

// What rescore_run would otherwise do silently, refused with an InputError: score only the
// scenes it has trajectories for (exit 0 with fewer rows than the run), or overwrite a run's own
// scores.csv while its manifest still names the first scorer (`out_dir` is the run or a run).
void check_rescore_folders(const std::string& run_dir, const std::string& out_dir);

// Writes scores.csv, trajectories.json and summary.json of a run's scenes (split order) into
// `run_dir` and fills result.summary and result.table: the end of run_evaluation, and what
// `s2sim merge` writes for the merged parts, so both give the same bytes.
void write_run_results(const std::string& run_dir, const std::string& split_label,
                       const std::string& policy_name, scoring::ScoringMode mode, int jobs,
                       EvaluationResult& result);

// The human-readable table of means (percentages) printed after a run.
std::string summary_table(const std::string& split, const std::string& policy,
                          scoring::ScoringMode mode, const std::vector<SceneResult>& scenes,
                          double wall_seconds);

}  // namespace s2sim::eval
