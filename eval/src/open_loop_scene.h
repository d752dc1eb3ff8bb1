#pragma once
// What the open-loop mode computes for one scene (one plan, rolled out and scored as NAVSIM
// does), and the passes over all scenes NAVSIM v2 needs. Shared by `eval` and `rescore`.

#include <filesystem>
#include <vector>

#include <s2sim/eval/open_loop.h>
#include <s2sim/eval/run_tables.h>
#include <s2sim/policy/guarded_policy.h>
#include <s2sim/scenarios/scene_store.h>
#include <s2sim/scoring/reference_cache.h>

#include "scene_map_table.h"
#include "sensor_setup.h"

namespace s2sim::eval {

// Everything one scene's evaluation reads, shared by all threads.
struct SceneEvaluation {
  const scenarios::SceneStore& store;
  const SceneMapTable& maps_by_name;
  scoring::ScoringMode mode;
  TrajectorySampling sampling;
  policy::GuardedPolicy* policy = nullptr;  // null: rescore the stored trajectory
  const SensorSetup* sensors = nullptr;
  std::filesystem::path aux_dir = {};  // where auxiliary outputs of plans go; empty: nowhere
  scoring::ReferenceCache* references = nullptr;  // PDM-Closed's stored plans, if any

  // Plans (or takes `stored`'s trajectory), rolls out and scores. Bad input and a failing
  // policy (InputError, PolicyError, PolicyUnavailable) make the scene invalid; anything else is
  // a bug and is thrown.
  SceneResult run(const scenarios::SceneSummary& summary, const SceneResult* stored) const;
};

// NAVSIM v2 one-stage EC: each valid scene paired with the previous valid scene of its sequence
// when it starts at most 0.55 s later; scenes without a pair keep EC = NaN (weight dropped).
void apply_two_frame_comfort(std::vector<SceneResult>& results);

// Scenes whose simulated states EC needs but that came from the journal.
std::vector<std::size_t> scenes_needing_states(const std::vector<SceneResult>& results);

// The run folder's row of a scene, and the layout of the mode's tables (without the split).
SceneRow scene_row(const SceneResult& result, scoring::ScoringMode mode);
RunTableLayout open_loop_layout(const std::string& policy_name, scoring::ScoringMode mode);

// The manifest's scorer section: the mode and the NAVSIM revision it reproduces.
nlohmann::ordered_json scorer_manifest(scoring::ScoringMode mode);

}  // namespace s2sim::eval
