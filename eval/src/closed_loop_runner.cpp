// The closed-loop mode as a SceneRunner: the open-loop mode's policy set-up, one episode per
// scene (closed_loop/episode_runner.h) scored as nuPlan and as closed-loop PDMS, the episode
// written beside the tables for the replay tools.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>

#include <s2sim/closed_loop/episode_scores.h>
#include <s2sim/closed_loop/reference_episode_cache.h>
#include <s2sim/closed_loop/sumo_agent_pool.h>
#include <s2sim/eval/closed_loop_eval.h>
#include <s2sim/policy/observation_builder.h>
#include <s2sim/scenarios/episode_store.h>
#include <s2sim/scenarios/split_definition.h>
#include <s2sim/scenarios/sumo_session.h>
#include <s2sim/scoring/reference_cache.h>
#include <s2sim/scoring/scene_preparation.h>
#include <s2sim/sim/atomic_file.h>
#include <s2sim/sim/input_error.h>

#include "policy_setup.h"
#include "scene_map_table.h"
#include "sensor_setup.h"

namespace s2sim::eval {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;
using namespace closed_loop;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// The horizon of an episode run on a scene's own log (+5 s at 10 Hz).
constexpr double kSceneLogHorizonS = 5.0;

// scores.csv's columns after token and valid (docs/metrics.md, "Closed loop"); the last, the
// closed-loop PDMS, is the episode's score.
const std::vector<TableColumn>& closed_loop_columns() {
  static const std::vector<TableColumn> columns = {
      {"no_ego_at_fault_collisions"},
      {"drivable_area_compliance"},
      {"driving_direction_compliance"},
      {"ego_is_making_progress"},
      {"ego_progress_along_expert_route"},
      {"time_to_collision_within_bound"},
      {"speed_limit_compliance"},
      {"ego_is_comfortable"},
      {"nuplan_score", "nuPlan"},
      {"pdms_no_at_fault_collisions", "NC"},
      {"pdms_drivable_area_compliance", "DAC"},
      {"pdms_ego_progress", "EP"},
      {"pdms_time_to_collision_within_bound", "TTC"},
      {"pdms_comfort", "Comf"},
      {"score", "PDMS"},
  };
  return columns;
}

std::vector<double> closed_loop_values(const EpisodeScores& s, const scoring::SubScores& pdms) {
  const NuplanScore& n = s.nuplan;
  return {n.no_ego_at_fault_collisions,
          n.drivable_area_compliance,
          n.driving_direction_compliance,
          n.ego_is_making_progress,
          n.ego_progress_along_expert_route,
          n.time_to_collision_within_bound,
          n.speed_limit_compliance,
          n.ego_is_comfortable,
          n.score,
          pdms.no_at_fault_collisions,
          pdms.drivable_area_compliance,
          pdms.ego_progress,
          pdms.time_to_collision_within_bound,
          pdms.comfort,
          pdms.score};
}

ordered_json pose_json(const sim::Pose2& p) {
  return {p.x, p.y, p.heading};
}

// docs/formats.md, "Episode files".
ordered_json episode_json(const Episode& e) {
  ordered_json j;
  j["format"] = "s2sim-episode/1";
  j["token"] = e.scene_token;
  j["t0_us"] = e.t0_us;
  j["horizon_s"] = e.settings.horizon_s;
  j["replan_period_s"] = e.settings.replan_period_s;
  j["step_s"] = e.settings.step_s;
  ordered_json ego = ordered_json::array();
  for (const sim::EgoState& s : e.ego) ego.push_back(s.as_array());
  j["ego"] = std::move(ego);
  ordered_json tracks = ordered_json::array();
  for (const AgentTrack& t : e.agent_tracks) {
    tracks.push_back({{"token", t.token},
                      {"type", std::string(scenarios::object_type_name(t.type))},
                      {"length_m", t.length_m},
                      {"width_m", t.width_m}});
  }
  j["agent_tracks"] = std::move(tracks);
  ordered_json steps = ordered_json::array();
  for (const std::vector<AgentState>& step : e.agents) {
    ordered_json agents = ordered_json::array();
    for (const AgentState& a : step) {
      agents.push_back({a.track, a.center_global.x, a.center_global.y, a.center_global.heading,
                        a.vx_mps, a.vy_mps});
    }
    steps.push_back(std::move(agents));
  }
  j["agents"] = std::move(steps);
  ordered_json plans = ordered_json::array();
  for (const PlanRecord& p : e.plans) {
    ordered_json poses = ordered_json::array();
    for (const sim::Pose2& q : p.poses_global) poses.push_back(pose_json(q));
    plans.push_back({{"step", p.step},
                     {"time_s", p.time_s},
                     {"interval_s", p.interval_s},
                     {"poses", std::move(poses)}});
  }
  j["plans"] = std::move(plans);
  ordered_json infractions = ordered_json::array();
  for (const Infraction& i : e.infractions) {
    infractions.push_back({{"time_s", i.time_s},
                           {"kind", infraction_kind_name(i.kind)},
                           {"object", i.object_token},
                           {"x_m", i.x_m},
                           {"y_m", i.y_m}});
  }
  j["infractions"] = std::move(infractions);
  ordered_json unrestored = ordered_json::array();
  for (const UnrestoredObject& u : e.unrestored_objects) {
    unrestored.push_back({{"token", u.token}, {"reason", u.reason}});
  }
  j["unrestored_objects"] = std::move(unrestored);
  return j;
}

// An episode as one line per key and one line per array element (a time step, a plan, an
// infraction): 40 % smaller than an indented dump, and still read step by step (about 160 kB
// for a 15 s episode with 20 objects).
std::string episode_file_text(const ordered_json& episode) {
  std::string text = "{";
  const char* separator = "\n ";
  for (const auto& [key, value] : episode.items()) {
    text.append(separator).append(ordered_json(key).dump()).append(": ");
    separator = ",\n ";
    if (!value.is_array() || value.empty()) {
      text.append(value.dump());
      continue;
    }
    const char* row_separator = "[\n  ";
    for (const ordered_json& row : value) {
      text.append(row_separator).append(row.dump());
      row_separator = ",\n  ";
    }
    text.append("\n ]");
  }
  return text.append("\n}\n");
}

ordered_json number_or_null(double v) {
  return std::isfinite(v) ? ordered_json(v) : ordered_json(nullptr);
}

// The guarded policy (watchdog, serialised calls) as run_episode asks it.
class GuardedAsPolicy final : public policy::Policy {
 public:
  explicit GuardedAsPolicy(policy::GuardedPolicy& guarded) : guarded_(guarded) {}
  const policy::PolicyInfo& info() const override { return guarded_.info(); }
  policy::Plan plan(const policy::Observation& o) override { return guarded_.plan(o); }

 private:
  policy::GuardedPolicy& guarded_;
};

class ClosedLoopRunner final : public SceneRunner {
 public:
  explicit ClosedLoopRunner(const ClosedLoopOptions& o) : o_(o) {}

  void open(const scenarios::SceneStore& store,
            const std::vector<scenarios::SceneSummary>& scenes) override {
    store_ = &store;
    scenes_ = &scenes;
    if (!o_.episodes_path.empty()) {
      episodes_ = std::make_unique<scenarios::EpisodeStore>(
          scenarios::EpisodeStore::open(o_.episodes_path));
      episodes_->check_split_hash(store.metadata().split_hash, o_.run.store_path);
    }
    setup_ = policy_setup(o_.run);
    policy_ = std::make_unique<policy::GuardedPolicy>(setup_.factory, o_.run.plan_timeout_s);
    if (const std::string missing = policy::unsupported_inputs(policy_->info().inputs);
        !missing.empty()) {
      throw InputError("policy '" + policy_->info().name + "' " + missing);
    }
    sensors_ = sensor_setup(o_.run.rig, o_.run.distortion, policy_->info());
    if (o_.agents == AgentsMode::kSumo) load_log_specs(store.metadata());
  }

  ordered_json scorer_manifest() const override {
    return {{"mode", "closed-loop"}, {"agents", std::string(agents_mode_name(o_.agents))}};
  }

  ordered_json manifest_sections() const override {
    const policy::PolicyInfo& info = policy_->info();
    ordered_json m;
    m["policy"] = policy_manifest(o_.run.policy, setup_, info);
    const double source_horizon_s = episodes_ ? episodes_->metadata().horizon_s : kSceneLogHorizonS;
    m["closed_loop"] = {
        {"agents", std::string(agents_mode_name(o_.agents))},
        {"horizon_s", o_.horizon_s},
        {"effective_horizon_s", std::min(o_.horizon_s, source_horizon_s)},
        {"replan_period_s", o_.replan_period_s},
        {"episodes",
         episodes_ ? ordered_json{{"source", "episode_store"},
                                  {"file", fs::path(o_.episodes_path).filename().string()},
                                  {"horizon_s", episodes_->metadata().horizon_s},
                                  {"split_hash", episodes_->metadata().split_hash}}
                   : ordered_json{{"source", "scene_logs"}, {"horizon_s", kSceneLogHorizonS}}},
        {"sumo_version", scenarios::sumo_version()}};
    m["plan_timeout_s"] = o_.run.plan_timeout_s;
    m["seed"] = o_.run.seed;
    if (!sensors_.request.empty()) m["sensors"] = sensors_manifest(sensors_);
    return m;
  }

  void comparable_manifests(ordered_json& run, ordered_json& now) const override {
    ignore_isolation(run, now);
  }

  RunTableLayout layout() const override {
    RunTableLayout l;
    l.policy_name = policy_->info().name;
    l.scorer_name = "closed-loop (" + std::string(agents_mode_name(o_.agents)) + " agents)";
    l.columns = closed_loop_columns();
    l.average_token = "average";
    return l;
  }

  void start(int jobs, const RunLog& log) override {
    setup_.events->attach(log);
    maps_by_name_ = load_maps(maps_, *scenes_, jobs, &log);
    fs::create_directories(fs::path(o_.run.run_dir) / "episodes");
    // Forked now, before the scenes' threads run, with the maps loaded for the workers to share.
    if (o_.agents == AgentsMode::kSumo) sumo_ = std::make_unique<SumoAgentPool>(jobs, sumo_world());
    if (!o_.reference_cache_dir.empty()) open_reference_cache(log);
  }

  void finish(std::vector<SceneRow>& rows, int jobs) override {
    (void)rows;
    (void)jobs;
    if (references_) references_->save();
  }

  SceneOutcome run_scene(std::size_t i) override {
    const scenarios::SceneSummary& s = (*scenes_)[i];
    SceneRow row = blank_row(s);
    try {
      const scenarios::Scene scene = store_->load(s.token);
      const maps::Map& map = maps_by_name_.at(scene.map_name);
      const scenarios::EpisodeLog log =
          episodes_ ? episodes_->load(s.token) : scenarios::episode_log_of_scene(scene);
      const EpisodeSettings settings{.horizon_s = o_.horizon_s,
                                     .replan_period_s = o_.replan_period_s};
      EpisodeWorld world{&scene, &log, &map, {}};
      if (!sensors_.request.empty()) world.sensors = {&sensors_.settings, sensors_.request};
      const scoring::PreparedScene prepared =
          scoring::prepare_scene(scene, map, scoring::ScorerVersion::kNavsimV1);
      const EpisodeScoringInputs inputs{&map, &log, &prepared};
      const auto make_agents = [&] {
        return o_.agents == AgentsMode::kSumo ? sumo_->agents_for(scene, episodes_ ? &log : nullptr)
                                              : make_background_agents(o_.agents, log, map);
      };
      GuardedAsPolicy policy(*policy_);
      const auto started = std::chrono::steady_clock::now();
      Episode episode = run_episode(world, policy, *make_agents(), settings);
      row.plan_seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      const EpisodeScores scores = score_episode(episode, inputs);
      episode.infractions = scores.infractions;
      const std::optional<scoring::ProposalMetrics> cached =
          references_ ? references_->find(s.token) : std::nullopt;
      const scoring::ProposalMetrics reference =
          cached ? *cached : pdm_closed_reference(world, *make_agents(), settings, inputs);
      if (references_ && !cached) references_->insert(s.token, reference);
      const scoring::SubScores pdms = closed_loop_pdms(scores.pdms_metrics, &reference);
      row.values = closed_loop_values(scores, pdms);
      row.valid = true;
      sim::write_file_atomically(
          (fs::path(o_.run.run_dir) / "episodes" / (s.token + ".json")).string(),
          episode_file_text(episode_json(episode)));
    } catch (const policy::PolicyUnavailable& e) {
      row.reason = std::string("policy: ") + e.what();
      row.lost = true;
    } catch (const policy::PolicyError& e) {
      row.reason = std::string("policy: ") + e.what();
    } catch (const InputError& e) {
      row.reason = e.what();
    }
    return {row, journal_entry(row)};
  }

  JournalKey check_journal_entry(const nlohmann::json& entry,
                                 const std::string& where) const override {
    if (!entry.is_object() || !entry.contains("token") || !entry["token"].is_string() ||
        !entry.contains("valid") || !entry["valid"].is_boolean() || !entry.contains("values") ||
        !entry["values"].is_array() || entry["values"].size() != closed_loop_columns().size()) {
      throw InputError(where + ": not a closed-loop journal entry");
    }
    return {entry["token"].get<std::string>(), entry.value("lost", false)};
  }

  SceneRow resume_scene(std::size_t i, const nlohmann::json& entry,
                        const std::string& where) override {
    (void)where;
    SceneRow row = blank_row((*scenes_)[i]);
    row.valid = entry["valid"].get<bool>();
    row.reason = entry.value("reason", std::string());
    row.lost = entry.value("lost", false);
    row.plan_seconds = entry.value("plan_seconds", 0.0);
    row.values.clear();
    for (const auto& v : entry["values"])
      row.values.push_back(v.is_number() ? v.get<double>() : kNaN);
    return row;
  }

 private:
  void open_reference_cache(const RunLog& log) {
    ReferenceEpisodeKey key;
    key.split_hash = store_->metadata().split_hash;
    key.map_hashes = scoring::reference_key(key.split_hash, maps_by_name_.loaded,
                                            scoring::ScorerVersion::kNavsimV1)
                         .map_hashes;
    key.agents = o_.agents;
    key.horizon_s = o_.horizon_s;
    key.replan_period_s = o_.replan_period_s;
    if (episodes_) {
      const scenarios::EpisodeStoreMetadata& m = episodes_->metadata();
      key.episodes = "store " + m.split_hash + " horizon " + std::to_string(m.horizon_s) +
                     " s2sim " + m.s2sim_version + " sumo " + m.sumo_version;
    }
    if (o_.agents == AgentsMode::kSumo) key.sumo_version = scenarios::sumo_version();
    references_ = std::make_unique<ReferenceEpisodeCache>(o_.reference_cache_dir, key);
    if (!references_->warning().empty()) log.warn(references_->warning());
    log.info("reference cache " + references_->file() + ": " +
             std::to_string(references_->stored()) + " reference episodes stored");
  }

  // Sumo agents restore a scene's SUMO state from its log's configuration, which the split
  // definition the scenes were generated from regenerates: the SPLIT argument when it is a
  // .yaml, else <name>.yaml beside the store, else the bundled scenarios/splits/<name>.yaml; the
  // first whose definition hash is the store's.
  void load_log_specs(const scenarios::StoreMetadata& store) {
    std::vector<std::string> candidates;
    if (o_.run.split_label.ends_with(".yaml")) candidates.push_back(o_.run.split_label);
    candidates.push_back(
        (fs::path(o_.run.store_path).parent_path() / (store.split_name + ".yaml")).string());
    candidates.push_back(scenarios::split_definition_file(store.split_name));
    std::string tried;
    for (const std::string& file : candidates) {
      if (!fs::exists(file)) continue;
      const scenarios::SplitDefinition definition = scenarios::load_split_definition(file);
      if (definition.definition_hash == store.definition_hash) {
        for (const scenarios::LogSpec& spec : definition.logs) log_specs_.emplace(spec.name, spec);
        return;
      }
      tried += (tried.empty() ? "" : ", ") + file + " (definition hash " +
               definition.definition_hash.substr(0, 16) + "…)";
    }
    throw InputError("--agents sumo: " + o_.run.store_path +
                     " was generated from a split definition '" + store.split_name + "' (hash " +
                     store.definition_hash.substr(0, 16) + "…) that is not here" +
                     (tried.empty() ? "" : "; found only " + tried) +
                     ": sumo agents regenerate the scenes' SUMO traffic from it; give its .yaml "
                     "as --split or put it beside the store");
  }

  // Runs in a worker: the scene's map (loaded before the fork) and its log's configuration,
  // made once per log and worker.
  SumoWorldLookup sumo_world() const {
    auto configs = std::make_shared<std::map<std::string, SumoAgentsConfig>>();
    return [this, configs](const scenarios::Scene& scene) {
      const maps::Map& map = maps_by_name_.at(scene.map_name);
      auto it = configs->find(scene.log_name);
      if (it == configs->end()) {
        const auto spec = log_specs_.find(scene.log_name);
        if (spec == log_specs_.end()) {
          throw InputError("scene " + scene.token + ": its log " + scene.log_name +
                           " is not in the split definition, so sumo agents cannot restore it");
        }
        it = configs->emplace(scene.log_name, sumo_agents_config(spec->second, map)).first;
      }
      return SumoEpisodeWorld{&map, &it->second};
    };
  }

  SceneRow blank_row(const scenarios::SceneSummary& s) const {
    SceneRow row;
    row.token = s.token;
    row.map_name = s.map_name;
    row.command = s.driving_command;
    row.values.assign(closed_loop_columns().size(), kNaN);
    return row;
  }

  static ordered_json journal_entry(const SceneRow& row) {
    ordered_json j;
    j["token"] = row.token;
    j["valid"] = row.valid;
    if (!row.reason.empty()) j["reason"] = row.reason;
    if (row.lost) j["lost"] = true;
    ordered_json values = ordered_json::array();
    for (double v : row.values) values.push_back(number_or_null(v));
    j["values"] = std::move(values);
    j["plan_seconds"] = row.plan_seconds;
    return j;
  }

  const ClosedLoopOptions& o_;
  const scenarios::SceneStore* store_ = nullptr;
  const std::vector<scenarios::SceneSummary>* scenes_ = nullptr;
  std::unique_ptr<scenarios::EpisodeStore> episodes_;
  PolicySetup setup_;
  std::unique_ptr<policy::GuardedPolicy> policy_;
  SensorSetup sensors_;
  scoring::SceneMaps maps_;
  SceneMapTable maps_by_name_;
  std::map<std::string, scenarios::LogSpec> log_specs_;
  std::unique_ptr<SumoAgentPool> sumo_;                // --agents sumo
  std::unique_ptr<ReferenceEpisodeCache> references_;  // --reference-cache
};

}  // namespace

std::string default_episode_store(const std::string& scene_store_path) {
  const std::string path = scenarios::default_episode_store_file(scene_store_path);
  return fs::exists(path) ? path : std::string();
}

RunFolderResult run_closed_loop(const ClosedLoopOptions& o) {
  // Checked before any scene, so a bad value is refused rather than making every episode invalid.
  const double steps = o.replan_period_s / 0.1;
  if (!(o.replan_period_s > 0.0 && o.replan_period_s <= 4.0 + 1e-9) ||
      std::abs(steps - std::round(steps)) > 1e-6) {
    throw InputError("--replan " + std::to_string(o.replan_period_s) +
                     ": the replanning period must be a multiple of 0.1 s, at most 4 s");
  }
  if (!(o.horizon_s >= 0.1)) {
    throw InputError("--horizon " + std::to_string(o.horizon_s) + ": at least one 0.1 s step");
  }
  const EvaluationOptions& r = o.run;
  RunFolderOptions f;
  f.store_path = r.store_path;
  f.split_label = r.split_label;
  f.run_dir = r.run_dir;
  f.resume = r.resume;
  f.tokens = r.tokens;
  f.limit = r.limit;
  f.shard = r.shard;
  f.jobs = r.jobs;
  f.progress = r.progress;
  ClosedLoopRunner runner(o);
  return fill_run_folder(f, runner);
}

}  // namespace s2sim::eval
