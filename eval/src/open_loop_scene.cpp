#include "open_loop_scene.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <set>

#include <s2sim/eval/score_table.h>
#include <s2sim/policy/observation_builder.h>
#include <s2sim/scoring/scene_preparation.h>
#include <s2sim/scoring/scene_scorer.h>
#include <s2sim/scoring/score_columns.h>
#include <s2sim/sensors/learning_targets.h>
#include <s2sim/sensors/sensor_files.h>
#include <s2sim/sim/atomic_file.h>
#include <s2sim/sim/input_error.h>

namespace s2sim::eval {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;
using scoring::ScoringMode;
using namespace policy;

// Two scenes of a log are a pair for EC when the later starts at most this long after the earlier
// (NAVSIM's infer_start_adjacent_mapping: 0.55 s).
constexpr std::int64_t kPairGap_us = 550'000;

// A plan's auxiliary outputs as `<aux_dir>/<token>.json` (the boxes) and
// `<token>_bev_semantic.png` (class ids as grey levels); docs/formats.md, "Auxiliary outputs".
void write_plan_aux(const fs::path& aux_dir, const std::string& token, const PlanAux& aux) {
  fs::create_directories(aux_dir);
  ordered_json j;
  j["format"] = "s2sim-aux/1";
  j["token"] = token;
  ordered_json boxes = ordered_json::array();
  for (const auto& b : aux.boxes) boxes.push_back({b[0], b[1], b[2], b[3], b[4]});
  j["boxes"] = std::move(boxes);
  const std::string png = token + "_bev_semantic.png";
  j["bev_semantic"] = aux.bev_semantic.empty() ? ordered_json(nullptr) : ordered_json(png);
  if (!aux.bev_semantic.empty()) {
    sensors::write_grey_png(aux_dir / png, sensors::kBevTargetCols, sensors::kBevTargetRows,
                            aux.bev_semantic);
  }
  sim::write_file_atomically((aux_dir / (token + ".json")).string(), j.dump(1) + "\n");
}

// The valid scenes of each driven sequence in t0 order. A NAVSIM log is one ego's drive; an
// s2sim log is a SUMO run with many egos, so a sequence is a (log, ego) pair: scenes of two
// different egos 0.5 s apart are not consecutive frames.
std::map<std::pair<std::string, std::string>, std::vector<std::size_t>> sequences(
    const std::vector<SceneResult>& results) {
  std::map<std::pair<std::string, std::string>, std::vector<std::size_t>> by_sequence;
  for (std::size_t i = 0; i < results.size(); ++i) {
    if (results[i].valid) {
      by_sequence[{results[i].log_name, results[i].ego_vehicle_id}].push_back(i);
    }
  }
  for (auto& [key, indices] : by_sequence) {
    std::stable_sort(indices.begin(), indices.end(), [&](std::size_t a, std::size_t b) {
      return results[a].t0_us < results[b].t0_us;
    });
  }
  return by_sequence;
}

}  // namespace

SceneResult SceneEvaluation::run(const scenarios::SceneSummary& summary,
                                 const SceneResult* stored) const {
  SceneResult r;
  r.token = summary.token;
  r.log_name = summary.log_name;
  r.ego_vehicle_id = summary.ego_vehicle_id;
  r.map_name = summary.map_name;
  r.t0_us = summary.t0_us;
  r.command = summary.driving_command;
  if (stored) {
    r.poses = stored->poses;
    r.interval_s = stored->interval_s;
    r.plan_seconds = stored->plan_seconds;
    if (!stored->valid && stored->poses.empty()) {
      r.reason = stored->reason;  // the policy gave nothing to rescore
      return r;
    }
  }
  try {
    const scenarios::Scene scene = store.load(summary.token);
    const maps::Map& map = maps_by_name.at(scene.map_name);
    const scoring::ScorerVersion version = scoring::scorer_version(mode);
    const scoring::PreparedScene prepared =
        references ? references->prepare(scene, map) : scoring::prepare_scene(scene, map, version);
    if (!stored) {
      BuiltinWorld world{&scene, prepared.context.ego, prepared.context.pdm_closed_trajectory};
      SensorInputs sensor_inputs;
      if (sensors && !sensors->request.empty()) {
        sensor_inputs = {&sensors->settings, sensors->request};
      }
      Observation obs =
          build_observation(scene, policy->info().inputs,
                            {prepared.context.centerline, prepared.centerline_speed_limits_mps,
                             prepared.red_light_stops, &map},
                            sensor_inputs);
      obs.world = &world;
      const auto start = std::chrono::steady_clock::now();
      Plan plan = policy->plan(obs);
      r.plan_seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      r.poses = std::move(plan.poses);
      r.interval_s = plan.interval_s;
      if (!plan.aux.empty() && !aux_dir.empty()) write_plan_aux(aux_dir, r.token, plan.aux);
    }
    if (const auto problem = plan_problem(Plan{r.poses, r.interval_s}, sampling)) {
      r.reason = "policy: " + *problem;
      // Keep a wrong-sized plan for inspection, but not one with NaN or infinite values: run
      // files hold finite numbers only.
      const bool finite = std::all_of(r.poses.begin(), r.poses.end(), [](const sim::Pose2& p) {
        return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.heading);
      });
      if (!finite || !std::isfinite(r.interval_s)) {
        r.poses.clear();
        r.interval_s = 0.0;
      }
      return r;
    }
    const scoring::SceneScorer scorer(prepared.context, version, prepared.drivable_map,
                                      prepared.context.pdm_closed_trajectory);
    scoring::SceneScorer::Result scored = scorer.score({r.interval_s, r.poses});
    r.scores = mode == ScoringMode::kNavsimV2ScorerOnly ? scored.scorer : scored.final;
    if (mode == ScoringMode::kNavsimV2) {
      for (std::string_view f : scored.human_filtered) r.human_filtered.emplace_back(f);
      r.simulated = std::move(scored.simulated);
    }
    r.valid = true;
  } catch (const PolicyUnavailable& e) {
    r.reason = std::string("policy: ") + e.what();
    r.lost = true;
  } catch (const PolicyError& e) {
    r.reason = std::string("policy: ") + e.what();
  } catch (const InputError& e) {
    r.reason = e.what();
  }
  return r;
}

// NAVSIM v2 one-stage EC: each valid scene paired with the previous valid scene of its sequence
// when it starts at most 0.55 s later; scenes without a pair keep EC = NaN (weight dropped).
void apply_two_frame_comfort(std::vector<SceneResult>& results) {
  for (const auto& [sequence, indices] : sequences(results)) {
    for (std::size_t k = 1; k < indices.size(); ++k) {
      SceneResult& current = results[indices[k]];
      const SceneResult& previous = results[indices[k - 1]];
      if (current.t0_us - previous.t0_us > kPairGap_us) continue;
      scoring::set_two_frame_extended_comfort(current.scores, current.simulated,
                                              previous.simulated);
    }
  }
}

// Scenes whose simulated states EC needs but that came from the journal.
std::vector<std::size_t> scenes_needing_states(const std::vector<SceneResult>& results) {
  std::vector<std::size_t> needed;
  std::set<std::size_t> set;
  for (const auto& [sequence, indices] : sequences(results)) {
    for (std::size_t k = 1; k < indices.size(); ++k) {
      if (results[indices[k]].t0_us - results[indices[k - 1]].t0_us > kPairGap_us) continue;
      for (std::size_t i : {indices[k], indices[k - 1]}) {
        if (results[i].simulated.empty()) set.insert(i);
      }
    }
  }
  needed.assign(set.begin(), set.end());
  return needed;
}

SceneRow scene_row(const SceneResult& r, ScoringMode mode) {
  SceneRow row;
  row.token = r.token;
  row.map_name = r.map_name;
  row.command = r.command;
  row.valid = r.valid;
  row.reason = r.reason;
  row.lost = r.lost;
  for (std::string_view column : scoring::score_columns(mode)) {
    row.values.push_back(r.valid
                             ? scoring::score_column_value(r.scores, column).value_or(std::nan(""))
                             : std::nan(""));
  }
  row.plan_seconds = r.plan_seconds;
  ordered_json t;
  t["token"] = r.token;
  t["interval_s"] = r.interval_s;
  ordered_json poses = ordered_json::array();
  for (const sim::Pose2& p : r.poses) poses.push_back({p.x, p.y, p.heading});
  t["poses"] = std::move(poses);
  row.trajectory = std::move(t);
  return row;
}

RunTableLayout open_loop_layout(const std::string& policy_name, ScoringMode mode) {
  // The printed table's short names (NAVSIM's abbreviations); v1's DDC is in scores.csv only.
  static const std::map<std::string_view, std::string> kHeaders = {
      {"no_at_fault_collisions", "NC"},
      {"drivable_area_compliance", "DAC"},
      {"driving_direction_compliance", "DDC"},
      {"traffic_light_compliance", "TLC"},
      {"ego_progress", "EP"},
      {"time_to_collision_within_bound", "TTC"},
      {"lane_keeping", "LK"},
      {"history_comfort", "HC"},
      {"two_frame_extended_comfort", "EC"},
      {"comfort", "Comf"}};
  RunTableLayout layout;
  layout.policy_name = policy_name;
  layout.scorer_name = std::string(scoring::scoring_mode_name(mode));
  for (std::string_view column : scoring::score_columns(mode)) {
    std::string header;
    if (column == "score") {
      header = mode == ScoringMode::kNavsimV1 ? "PDMS" : "EPDMS";
    } else if (const auto it = kHeaders.find(column); it != kHeaders.end()) {
      header = it->second;
    }
    if (mode == ScoringMode::kNavsimV1 && column == "driving_direction_compliance") header.clear();
    layout.columns.push_back({std::string(column), header});
  }
  layout.average_token = average_row_token(mode);
  return layout;
}

ordered_json scorer_manifest(ScoringMode mode) {
  return {{"mode", std::string(scoring::scoring_mode_name(mode))},
          {"navsim_revision", mode == ScoringMode::kNavsimV1
                                  ? "v1.1 (0811876c274e8b058ab2be9b3dcd4d37bd23f177)"
                                  : "v2.2 (359c7f72304bfa8273e754224a213d3751bd2340)"}};
}

}  // namespace s2sim::eval
