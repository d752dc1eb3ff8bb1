#include "s2sim/policy/evaluation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <thread>

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/spdlog.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <s2sim/maps/map_store.h>
#include <s2sim/policy/builtin_policies.h>
#include <s2sim/policy/observation_builder.h>
#include <s2sim/policy/plugin_policy.h>
#include <s2sim/policy/policy_config.h>
#include <s2sim/policy/progress_meter.h>
#include <s2sim/policy/remote_policy.h>
#include <s2sim/policy/score_table.h>
#include <s2sim/scenarios/scene_store.h>
#include <s2sim/scenarios/split_definition.h>
#include <s2sim/scoring/reference_cache.h>
#include <s2sim/scoring/scene_maps.h>
#include <s2sim/scoring/scene_preparation.h>
#include <s2sim/scoring/scene_scorer.h>
#include <s2sim/sensors/learning_targets.h>
#include <s2sim/sensors/sensor_files.h>
#include <s2sim/sensors/sensor_suite.h>
#include <s2sim/sim/atomic_file.h>
#include <s2sim/sim/content_hash.h>
#include <s2sim/sim/input_error.h>
#include <s2sim/sim/json_input.h>
#include <s2sim/sim/version.h>

#include "run_folder_safety.h"
#include "scene_result_json.h"
#include "unexpected_exit_guard.h"

namespace s2sim::policy {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;
using scoring::ScoringMode;

constexpr const char* kRunFormat = "s2sim-run/1";
constexpr const char* kTrajectoriesFormat = "s2sim-trajectories/1";
// Two scenes of a log are a pair for EC when the later starts at most this long after the earlier
// (NAVSIM's infer_start_adjacent_mapping: 0.55 s).
constexpr std::int64_t kPairGap_us = 550'000;

std::string navsim_revision(ScoringMode mode) {
  return mode == ScoringMode::kNavsimV1 ? "v1.1 (0811876c274e8b058ab2be9b3dcd4d37bd23f177)"
                                        : "v2.2 (359c7f72304bfa8273e754224a213d3751bd2340)";
}

ProgressMeter::Style progress_style(ProgressDisplay d) {
  switch (d) {
    case ProgressDisplay::kBar:
      return ProgressMeter::Style::kBar;
    case ProgressDisplay::kLines:
      return ProgressMeter::Style::kLines;
    case ProgressDisplay::kNone:
      return ProgressMeter::Style::kNone;
    case ProgressDisplay::kAuto:
      break;
  }
  return ProgressMeter::automatic();
}

std::string host_cpu() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(colon + 2);
    }
  }
  return "unknown";
}

int effective_jobs(int jobs) {
  if (jobs > 0) return jobs;
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

// Where a remote policy's restarts are written: the run's log once it is open (the policy is
// made, and may restart, before the run folder exists).
class PolicyEvents {
 public:
  void attach(std::shared_ptr<spdlog::logger> log) {
    std::lock_guard<std::mutex> lock(mutex_);
    log_ = std::move(log);
  }
  void write(const std::string& event) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (log_) log_->warn("{}", event);
  }

 private:
  std::mutex mutex_;
  std::shared_ptr<spdlog::logger> log_;
};

// The policy to evaluate, and how to make more instances of it.
struct PolicySetup {
  PolicyFactory factory;
  ordered_json config = ordered_json::object();
  std::shared_ptr<PolicyEvents> events = std::make_shared<PolicyEvents>();
};

// "remote:ADDRESS" -> ADDRESS; "remote" -> ""; anything else -> nullopt.
std::optional<std::string> remote_address(const std::string& spec) {
  if (spec == "remote") return std::string();
  if (spec.rfind("remote:", 0) == 0) return spec.substr(7);
  return std::nullopt;
}

std::string self_executable() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw InputError("--isolate: cannot find the s2sim executable (/proc/self/exe)");
  return self.string();
}

PolicySetup remote_setup(const EvaluationOptions& o, const PolicyConfig& parsed,
                         const std::optional<std::string>& address) {
  RemotePolicyOptions r;
  r.config = parsed.entries();
  r.plan_timeout_s = o.plan_timeout_s;
  r.start_timeout_s = o.server_start_timeout_s;
  r.max_restarts = o.policy_restarts;
  r.batch_wait_ms = o.batch_wait_ms;
  r.allow_non_loopback = o.allow_non_loopback;
  if (o.isolate) {
    if (address) throw InputError("--isolate: runs an in-process policy, not '" + o.policy + "'");
    if (!o.policy_server.empty())
      throw InputError("--isolate and --policy-server exclude each other");
    if (o.policy == "human" || o.policy == "pdm_closed") {
      throw InputError("--isolate: the built-in '" + o.policy +
                       "' reads the scene's ground truth directly and runs in-process only");
    }
    const std::string policy =
        is_builtin_policy(o.policy) ? o.policy : fs::absolute(o.policy).string();
    r.server_argv = {o.policy_host_program.empty() ? self_executable() : o.policy_host_program,
                     "policy-host", "--policy", policy};
    for (const std::string& entry : o.policy_config) {
      r.server_argv.push_back("--policy-config");
      r.server_argv.push_back(entry);
    }
    r.server_argv.insert(r.server_argv.end(), {"--address", "{address}", "--once"});
    r.config.clear();  // the child reads the config from its command line
  } else {
    r.address = *address;
    r.server_command = o.policy_server;
    if (r.address.empty() && r.server_command.empty()) {
      throw InputError(
          "--policy remote: give the server's address (remote:unix:PATH or "
          "remote:tcp:127.0.0.1:PORT) or a --policy-server command");
    }
  }
  PolicySetup s;
  r.on_event = [events = s.events](const std::string& e) { events->write(e); };
  s.factory = [r] { return make_remote_policy(r); };
  for (const auto& [key, value] : parsed.entries()) s.config[key] = value;
  return s;
}

PolicySetup policy_setup(const EvaluationOptions& o) {
  PolicySetup s;
  const PolicyConfig parsed = PolicyConfig::parse(o.policy_config, o.policy);
  const std::optional<std::string> address = remote_address(o.policy);
  if (!o.policy_server.empty() && !address) {
    throw InputError("--policy-server: use it with --policy remote (or remote:ADDRESS), not '" +
                     o.policy + "'");
  }
  if (address || o.isolate) return remote_setup(o, parsed, address);
  for (const auto& [key, value] : parsed.entries()) s.config[key] = value;
  if (is_builtin_policy(o.policy)) {
    s.factory = [name = o.policy, entries = o.policy_config] {
      PolicyConfig config = PolicyConfig::parse(entries, name);
      return make_builtin_policy(name, config);
    };
  } else if (o.policy.find('/') != std::string::npos || o.policy.ends_with(".so")) {
    s.factory = [path = fs::absolute(o.policy).string(), lines = parsed.to_lines()] {
      return load_plugin_policy(path, lines);
    };
  } else {
    PolicyConfig unused = PolicyConfig::parse({}, o.policy);
    make_builtin_policy(o.policy, unused);  // throws the "unknown policy" message
  }
  return s;
}

// The scenes to evaluate, in split order.
std::vector<scenarios::SceneSummary> select_scenes(const scenarios::SceneStore& store,
                                                   const EvaluationOptions& o) {
  std::vector<scenarios::SceneSummary> all = store.list();
  if (!o.tokens.empty()) {
    const std::set<std::string> wanted(o.tokens.begin(), o.tokens.end());
    std::set<std::string> found;
    std::vector<scenarios::SceneSummary> picked;
    for (auto& s : all) {
      if (wanted.count(s.token)) {
        found.insert(s.token);
        picked.push_back(std::move(s));
      }
    }
    std::string unknown;
    for (const std::string& t : wanted) {
      if (!found.count(t)) unknown += (unknown.empty() ? "" : ", ") + t;
    }
    if (!unknown.empty()) {
      throw InputError("--scenes: not in " + store.path() + ": " + unknown);
    }
    all = std::move(picked);
  }
  if (o.limit > 0 && all.size() > o.limit) all.resize(o.limit);
  if (all.empty()) throw InputError(store.path() + ": no scenes to evaluate");
  return all;
}

// How a run renders sensors: what the policy needs, with which rig (and the rig file's hash,
// so a resumed run notices an edited rig).
struct SensorSetup {
  sensors::SensorRequest request;
  sensors::SensorSettings settings;
  std::string rig_sha256;
};

SensorSetup sensor_setup(const EvaluationOptions& o, const PolicyInfo& info) {
  SensorSetup setup;
  // The rig is read even for policies without sensors, so a bad --rig fails every run alike.
  try {
    setup.settings.rig = sensors::resolve_camera_rig(o.rig);
  } catch (const std::exception& e) {
    throw InputError(std::string("--rig: ") + e.what());
  }
  setup.settings.distortion = o.distortion;
  setup.request = combined_request(info, setup.settings.rig);
  if (!setup.request.empty()) {
    if (const std::string why = sensors::unsupported_sensors(setup.request, setup.settings.rig);
        !why.empty()) {
      throw InputError("policy '" + info.name + "' " + why);
    }
    std::ifstream in(setup.settings.rig.source, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    setup.rig_sha256 = sim::sha256_hex(bytes);
  }
  return setup;
}

ordered_json lidar_json(const sensors::LidarModel& l) {
  return {{"beams", l.beams},
          {"vertical_min_deg", l.vertical_min_deg},
          {"vertical_max_deg", l.vertical_max_deg},
          {"azimuth_step_deg", l.azimuth_step_deg},
          {"max_range_m", l.max_range_m},
          {"mount_m", {l.mount_x_m, l.mount_y_m, l.mount_z_m}}};
}

// The manifest without its run-specific part ("run": jobs, host), which is what a resumed run
// must agree on.
ordered_json manifest_identity(const EvaluationOptions& o, const scenarios::SceneStore& store,
                               const std::vector<scenarios::SceneSummary>& scenes,
                               const PolicyInfo& info, const ordered_json& config,
                               const SensorSetup& sensors) {
  ordered_json m;
  m["format"] = kRunFormat;
  m["s2sim"] = {{"version", kVersion}, {"git_revision", kGitRevision}};
  m["scorer"] = {{"mode", std::string(scoring::scoring_mode_name(o.mode))},
                 {"navsim_revision", navsim_revision(o.mode)}};
  ordered_json selection;
  selection["tokens"] = o.tokens.empty() ? ordered_json(nullptr) : ordered_json(o.tokens);
  selection["limit"] = o.limit;
  m["split"] = {{"label", o.split_label},
                {"name", store.metadata().split_name},
                {"store", fs::absolute(store.path()).lexically_normal().string()},
                {"hash", store.metadata().split_hash},
                {"scenes", scenes.size()},
                {"selection", selection}};
  m["policy"] = {{"spec", o.policy},
                 {"name", info.name},
                 {"source", info.source},
                 {"config", config},
                 {"abi_version", info.abi_version},
                 {"inputs", info.inputs},
                 {"thread_safe", info.thread_safe}};
  // Only remote and isolated policies have this part, so other runs keep their manifests. The
  // address is left out: a resumed run may reach the same server somewhere else.
  if (info.remote) {
    const RemotePolicyInfo& r = *info.remote;
    m["policy"]["remote"] = {
        {"protocol", r.protocol},
        {"address_kind", r.address_kind},
        {"server_command", r.server_command},
        {"isolated", r.isolated},
        {"max_batch", r.max_batch},
        {"checkpoint", {{"path", r.checkpoint_path}, {"sha256", r.checkpoint_sha256}}}};
  }
  m["trajectory_sampling"] = {{"num_poses", o.sampling.num_poses},
                              {"interval_s", o.sampling.interval_s}};
  m["plan_timeout_s"] = o.plan_timeout_s;
  m["seed"] = o.seed;
  // Only runs with sensors have this section, so runs without keep their manifests.
  if (!sensors.request.empty()) {
    m["sensors"] = {{"request", sensors::format_sensor_request(sensors.request)},
                    {"rig", sensors.settings.rig.name},
                    {"rig_sha256", sensors.rig_sha256},
                    {"distortion", sensors.settings.distortion},
                    {"lidar", lidar_json(sensors.settings.lidar)}};
  }
  // Only parts of a sharded run have this, and it is all that differs between them (`s2sim
  // merge` checks the rest and leaves it out of the merged manifest).
  if (o.shard.count > 0) {
    m["shard"] = {{"index", o.shard.index},
                  {"count", o.shard.count},
                  {"scenes", scenes_of_shard(scenes, o.shard).size()}};
  }
  return m;
}

// The first field (in the manifest's own order) where a resumed run's manifest differs from the
// one this command would write, as "path: run has X, this command Y"; "" when they agree.
std::string first_difference(const ordered_json& run, const ordered_json& now,
                             const std::string& path) {
  if (run.is_object() && now.is_object()) {
    for (const auto& [key, value] : now.items()) {
      if (!run.contains(key)) return path + key + ": missing in the run's manifest";
      const std::string d = first_difference(run[key], value, path + key + ".");
      if (!d.empty()) return d;
    }
    for (const auto& [key, value] : run.items()) {
      if (!now.contains(key)) return path + key + ": not in this command";
    }
    return "";
  }
  if (run == now) return "";
  const std::string where = path.empty() ? path : path.substr(0, path.size() - 1);
  return where + ": the run has " + run.dump() + ", this command " + now.dump();
}

// The manifests as --resume compares them: `--isolate` runs the same policy (policy.spec) in a
// child process, with the same numbers, so a run may be resumed with it switched on (the cure
// for a plugin that ended the run by exiting) or off. Only what says how it was run is left out:
// the remote part, the source (the child's command line instead of the plugin path) and
// thread_safe (the client to the child is).
bool isolated(const ordered_json& m) {
  return m.contains("policy") && m["policy"].contains("remote") &&
         m["policy"]["remote"].value("isolated", false);
}
ordered_json without_isolation(ordered_json m, bool either_isolated) {
  if (either_isolated && m.contains("policy")) {
    m["policy"].erase("remote");
    m["policy"].erase("source");
    m["policy"].erase("thread_safe");
  }
  return m;
}

// The per-scene journal: one JSON line per finished scene, appended and flushed as it finishes,
// so a killed run loses at most the scene in flight.
class Journal {
 public:
  explicit Journal(const std::string& path) : path_(path) {}

  // Reads what an interrupted run finished; a truncated last line (the kill) is dropped and the
  // file rewritten without it. Scenes lost to an unreachable policy are left to plan again. Any
  // other line whose checksum does not match was edited or damaged: the run would trust a
  // result s2sim did not compute, so it stops, naming the line.
  std::map<std::string, SceneResult> load() {
    std::map<std::string, SceneResult> done;
    std::ifstream in(path_);
    if (!in) return done;
    std::string kept;
    std::size_t line_number = 0;
    for (std::string line; std::getline(in, line);) {
      ++line_number;
      const bool unterminated = in.eof();
      if (line.empty()) continue;
      const std::optional<std::string> json = unsealed_journal_line(line);
      if (!json) {
        if (unterminated) continue;  // cut off mid-write
        throw InputError(path_ + ":" + std::to_string(line_number) +
                         ": damaged or edited journal line (checksum mismatch); delete that "
                         "line to plan its scene again, or start a new run");
      }
      const nlohmann::json j = nlohmann::json::parse(*json);
      SceneResult r = parse_scene_result(j, path_ + ":" + std::to_string(line_number));
      kept += line + "\n";
      if (r.lost) {
        done.erase(r.token);  // planned again; its new line comes later in the journal
        continue;
      }
      done[r.token] = std::move(r);
    }
    sim::write_file_atomically(path_, kept);
    return done;
  }

  void open_for_append() {
    file_ = std::fopen(path_.c_str(), "a");
    if (!file_) throw std::runtime_error(path_ + ": cannot open the journal for writing");
  }
  ~Journal() {
    if (file_) std::fclose(file_);
  }

  void append(const SceneResult& r) {
    const std::string line = sealed_journal_line(scene_result_json(r).dump()) + "\n";
    std::lock_guard<std::mutex> lock(mutex_);
    std::fwrite(line.data(), 1, line.size(), file_);
    std::fflush(file_);
  }

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
  std::mutex mutex_;
};

// The maps a set of scenes needs, loaded once (compiled-map cache) before the threads start. A
// map that cannot be loaded (missing, broken network file) costs only its own scenes: they are
// invalid with the map's error as the reason.
struct SceneMapTable {
  std::map<std::string, const maps::Map*> loaded;
  std::map<std::string, std::string> errors;

  const maps::Map& at(const std::string& map_name) const {
    if (const auto e = errors.find(map_name); e != errors.end()) throw InputError(e->second);
    return *loaded.at(map_name);
  }
};

SceneMapTable load_maps(scoring::SceneMaps& maps,
                        const std::vector<scenarios::SceneSummary>& scenes, int jobs,
                        spdlog::logger* log = nullptr) {
  // Distinct maps in scene order, loaded side by side (each builds its own polygon index); the
  // table and the warnings follow that order, whatever finished first.
  std::vector<std::string> names;
  for (const auto& s : scenes) {
    if (std::find(names.begin(), names.end(), s.map_name) == names.end())
      names.push_back(s.map_name);
  }
  std::vector<const maps::Map*> loaded(names.size(), nullptr);
  std::vector<std::string> errors(names.size());
  tbb::task_arena arena(jobs);
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, names.size(), [&](std::size_t i) {
      try {
        loaded[i] = &maps.get(names[i]);
      } catch (const InputError& e) {
        errors[i] = e.what();
      }
    });
  });
  SceneMapTable table;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (loaded[i]) {
      table.loaded.emplace(names[i], loaded[i]);
      continue;
    }
    table.errors.emplace(names[i], errors[i]);
    if (log) log->warn("map {} cannot be loaded, its scenes are invalid: {}", names[i], errors[i]);
  }
  return table;
}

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

// Everything one scene's evaluation reads, shared by all threads.
struct SceneEvaluation {
  const scenarios::SceneStore& store;
  const SceneMapTable& maps_by_name;
  ScoringMode mode;
  TrajectorySampling sampling;
  GuardedPolicy* policy = nullptr;  // null: rescore the stored trajectory
  const SensorSetup* sensors = nullptr;
  fs::path aux_dir = {};  // where auxiliary outputs of plans go; empty: nowhere
  scoring::ReferenceCache* references = nullptr;  // PDM-Closed's stored plans, if any

  SceneResult run(const scenarios::SceneSummary& summary, const SceneResult* stored) const {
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
      const scoring::PreparedScene prepared = references
                                                  ? references->prepare(scene, map)
                                                  : scoring::prepare_scene(scene, map, version);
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
    } catch (const std::exception& e) {
      r.reason = std::string("internal error: ") + e.what();
    }
    return r;
  }
};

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

ordered_json trajectories_json(const std::string& split, const std::vector<SceneResult>& rs) {
  ordered_json j;
  j["format"] = kTrajectoriesFormat;
  j["split"] = split;
  ordered_json list = ordered_json::array();
  for (const SceneResult& r : rs) {
    ordered_json t;
    t["token"] = r.token;
    t["interval_s"] = r.interval_s;
    ordered_json poses = ordered_json::array();
    for (const sim::Pose2& p : r.poses) poses.push_back({p.x, p.y, p.heading});
    t["poses"] = std::move(poses);
    list.push_back(std::move(t));
  }
  j["trajectories"] = std::move(list);
  return j;
}

std::vector<ScoreRow> score_rows(const std::vector<SceneResult>& results) {
  std::vector<ScoreRow> rows;
  rows.reserve(results.size());
  for (const SceneResult& r : results) rows.push_back({r.token, r.valid, r.scores});
  return rows;
}

ordered_json summary_json(const std::string& split, const std::string& policy, ScoringMode mode,
                          const std::vector<SceneResult>& results, std::size_t resumed,
                          double wall_seconds, int jobs) {
  ordered_json s;
  s["split"] = split;
  s["policy"] = policy;
  s["scorer"] = std::string(scoring::scoring_mode_name(mode));
  std::size_t valid = 0;
  for (const auto& r : results) valid += r.valid ? 1 : 0;
  s["scenes"] = results.size();
  s["valid"] = valid;
  s["invalid"] = results.size() - valid;
  const auto columns = scoring::score_columns(mode);
  const auto means = column_means(mode, score_rows(results));
  ordered_json metrics;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    metrics[std::string(columns[i])] = means[i] ? ordered_json(*means[i]) : ordered_json(nullptr);
  }
  s["metrics"] = std::move(metrics);
  // Breakdowns a researcher asks for first: where (map) and what (driving command).
  const auto breakdown = [&](auto key_of) {
    std::map<std::string, std::vector<const SceneResult*>> groups;
    for (const auto& r : results) groups[key_of(r)].push_back(&r);
    ordered_json out;
    for (const auto& [key, members] : groups) {
      std::vector<ScoreRow> rows;
      for (const SceneResult* r : members) rows.push_back({r->token, r->valid, r->scores});
      const auto m = column_means(mode, rows);
      out[key] = {{"scenes", members.size()},
                  {"score", m.back() ? ordered_json(*m.back()) : ordered_json(nullptr)}};
    }
    return out;
  };
  s["by_map"] = breakdown([](const SceneResult& r) { return r.map_name; });
  s["by_command"] = breakdown(
      [](const SceneResult& r) { return std::string(scenarios::driving_command_name(r.command)); });
  ordered_json invalid = ordered_json::array();
  for (const auto& r : results) {
    if (!r.valid) invalid.push_back({{"token", r.token}, {"reason", r.reason}});
  }
  s["invalid_scenes"] = std::move(invalid);
  double plan_total = 0.0;
  for (const auto& r : results) plan_total += r.plan_seconds;
  s["timing"] = {{"wall_s", wall_seconds},
                 {"scenes_per_s", wall_seconds > 0 ? results.size() / wall_seconds : 0.0},
                 {"mean_plan_ms", results.empty() ? 0.0 : 1e3 * plan_total / results.size()},
                 {"resumed_scenes", resumed},
                 {"jobs", jobs}};
  return s;
}

std::shared_ptr<spdlog::logger> run_logger(const std::string& path) {
  auto sink = std::make_shared<spdlog::sinks::basic_file_sink_mt>(path, /*truncate=*/false);
  auto logger = std::make_shared<spdlog::logger>("run", sink);
  logger->set_pattern("%Y-%m-%d %H:%M:%S.%e %l %v");
  logger->flush_on(spdlog::level::info);
  return logger;
}

}  // namespace

std::string summary_table(const std::string& split, const std::string& policy, ScoringMode mode,
                          const std::vector<SceneResult>& scenes, double wall_seconds) {
  struct Column {
    const char* header;
    std::string_view metric;
  };
  const std::vector<Column> v1 = {{"NC", "no_at_fault_collisions"},
                                  {"DAC", "drivable_area_compliance"},
                                  {"EP", "ego_progress"},
                                  {"TTC", "time_to_collision_within_bound"},
                                  {"Comf", "comfort"},
                                  {"PDMS", "score"}};
  const std::vector<Column> v2 = {{"NC", "no_at_fault_collisions"},
                                  {"DAC", "drivable_area_compliance"},
                                  {"DDC", "driving_direction_compliance"},
                                  {"TLC", "traffic_light_compliance"},
                                  {"EP", "ego_progress"},
                                  {"TTC", "time_to_collision_within_bound"},
                                  {"LK", "lane_keeping"},
                                  {"HC", "history_comfort"},
                                  {"EC", "two_frame_extended_comfort"},
                                  {"EPDMS", "score"}};
  std::vector<Column> cols = mode == ScoringMode::kNavsimV1 ? v1 : v2;
  if (mode == ScoringMode::kNavsimV2ScorerOnly) {
    cols.erase(cols.begin() + 8);  // no EC before the final score
  }
  const auto all = scoring::score_columns(mode);
  const auto means = column_means(mode, score_rows(scenes));
  std::size_t valid = 0;
  for (const auto& r : scenes) valid += r.valid ? 1 : 0;
  char head[256];
  std::snprintf(
      head, sizeof(head), "%s | %s | %s | %zu scenes (%zu valid) | %.1f s (%.1f scenes/s)\n",
      split.c_str(), policy.c_str(), std::string(scoring::scoring_mode_name(mode)).c_str(),
      scenes.size(), valid, wall_seconds, wall_seconds > 0 ? scenes.size() / wall_seconds : 0.0);
  std::string header, values;
  for (const Column& c : cols) {
    char h[16], v[16];
    std::snprintf(h, sizeof(h), "%7s", c.header);
    const auto it = std::find(all.begin(), all.end(), c.metric);
    const auto& mean = means[static_cast<std::size_t>(it - all.begin())];
    if (mean) {
      std::snprintf(v, sizeof(v), "%7.1f", 100.0 * *mean);
    } else {
      std::snprintf(v, sizeof(v), "%7s", "-");
    }
    header += h;
    values += v;
  }
  return std::string(head) + header + "\n" + values + "\n";
}

void write_run_results(const std::string& run_dir, const std::string& split_label,
                       const std::string& policy_name, ScoringMode mode, int jobs,
                       EvaluationResult& result) {
  const fs::path dir(run_dir);
  sim::write_file_atomically((dir / "scores.csv").string(),
                             score_table_csv(mode, score_rows(result.scenes)));
  sim::write_file_atomically((dir / "trajectories.json").string(),
                             trajectories_json(split_label, result.scenes).dump(1) + "\n");
  result.summary = summary_json(split_label, policy_name, mode, result.scenes, result.resumed,
                                result.wall_seconds, jobs);
  sim::write_file_atomically((dir / "summary.json").string(), result.summary.dump(2) + "\n");
  result.table = summary_table(split_label, policy_name, mode, result.scenes, result.wall_seconds);
}

EvaluationResult run_evaluation(const EvaluationOptions& o) {
  const auto wall_start = std::chrono::steady_clock::now();
  check_run_folder(o.run_dir, o.resume);
  // From here on a plugin's exit() (in create or plan) must not end s2sim with its status.
  const UnexpectedExitGuard exit_guard(o.run_dir);
  const scenarios::SceneStore store = scenarios::SceneStore::open(o.store_path);
  store.verify_split_hash();
  const std::vector<scenarios::SceneSummary> selected = select_scenes(store, o);
  const std::vector<scenarios::SceneSummary> scenes = scenes_of_shard(selected, o.shard);
  const PolicySetup setup = policy_setup(o);
  GuardedPolicy policy(setup.factory, o.plan_timeout_s);
  if (const std::string missing = unsupported_inputs(policy.info().inputs); !missing.empty()) {
    throw InputError("policy '" + policy.info().name + "' " + missing);
  }
  const SensorSetup sensors = sensor_setup(o, policy.info());
  const int jobs = effective_jobs(o.jobs);

  // The run folder: a new one, or the interrupted run to resume.
  const fs::path dir(o.run_dir);
  const fs::path manifest_path = dir / "manifest.json";
  ordered_json manifest =
      manifest_identity(o, store, selected, policy.info(), setup.config, sensors);
  fs::create_directories(dir);
  const RunFolderLock lock(dir.string());  // before the manifest is read: one run per folder
  if (fs::exists(manifest_path)) {
    if (!o.resume) {
      throw InputError(o.run_dir +
                       ": already holds a run; pass --resume to continue it or "
                       "choose another --out");
    }
    ordered_json previous =
        ordered_json::parse(json_input::parse_file(manifest_path.string()).dump());
    previous.erase("run");
    const bool either_isolated = isolated(previous) || isolated(manifest);
    const std::string diff = first_difference(without_isolation(previous, either_isolated),
                                              without_isolation(manifest, either_isolated), "");
    if (!diff.empty()) throw InputError(o.run_dir + ": cannot resume: " + diff);
  }
  ordered_json full_manifest = manifest;
  full_manifest["run"] = {
      {"jobs", jobs},
      {"host", {{"cpu", host_cpu()}, {"cores", std::thread::hardware_concurrency()}}}};
  sim::write_file_atomically(manifest_path.string(), full_manifest.dump(2) + "\n");

  auto log = run_logger((dir / "run.log").string());
  setup.events->attach(log);
  log->info("eval {} with {} ({}), {} scenes, {} jobs{}", o.split_label, policy.info().name,
            scoring::scoring_mode_name(o.mode), scenes.size(), jobs, o.resume ? ", resuming" : "");

  Journal journal((dir / "journal.jsonl").string());
  std::map<std::string, SceneResult> finished = journal.load();
  journal.open_for_append();

  scoring::SceneMaps maps;
  const SceneMapTable maps_by_name = load_maps(maps, scenes, jobs, log.get());
  SceneEvaluation evaluation{store,   maps_by_name, o.mode,     o.sampling,
                             &policy, &sensors,     dir / "aux"};
  SceneEvaluation rescoring{store, maps_by_name, o.mode, o.sampling, nullptr};

  EvaluationResult result;
  result.scenes.resize(scenes.size());
  std::vector<std::size_t> pending;
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    const auto it = finished.find(scenes[i].token);
    if (it == finished.end()) {
      pending.push_back(i);
    } else {
      SceneResult& r = result.scenes[i];
      r = it->second;
      r.log_name = scenes[i].log_name;
      r.ego_vehicle_id = scenes[i].ego_vehicle_id;
      r.map_name = scenes[i].map_name;
      r.t0_us = scenes[i].t0_us;
      r.command = scenes[i].driving_command;
      ++result.resumed;
    }
  }
  if (result.resumed) log->info("{} scenes taken from the journal", result.resumed);

  ProgressMeter meter("eval " + o.split_label, pending.size(), progress_style(o.progress));
  tbb::task_arena arena(jobs);
  arena.execute([&] {
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, pending.size(), 1),
        [&](const tbb::blocked_range<std::size_t>& range) {
          for (std::size_t k = range.begin(); k != range.end(); ++k) {
            const std::size_t i = pending[k];
            const UnexpectedExitGuard::Scene in_flight(scenes[i].token);
            SceneResult r = evaluation.run(scenes[i], nullptr);
            if (!r.valid) log->warn("scene {} invalid: {}", r.token, r.reason);
            journal.append(r);
            result.scenes[i] = std::move(r);
            meter.advance();
          }
        },
        tbb::simple_partitioner());
  });
  meter.finish();

  if (o.mode == ScoringMode::kNavsimV2) {
    // EC needs both scenes' simulated states; re-simulate the journal's (deterministic).
    const std::vector<std::size_t> needed = scenes_needing_states(result.scenes);
    arena.execute([&] {
      tbb::parallel_for(std::size_t{0}, needed.size(), [&](std::size_t k) {
        const std::size_t i = needed[k];
        SceneResult again = rescoring.run(scenes[i], &result.scenes[i]);
        result.scenes[i].simulated = std::move(again.simulated);
      });
    });
    apply_two_frame_comfort(result.scenes);
  }

  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  write_run_results(dir.string(), o.split_label, policy.info().name, o.mode, jobs, result);
  log->info("done in {:.1f} s\n{}", result.wall_seconds, result.table);
  return result;
}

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
  const fs::path out(out_dir);
  fs::create_directories(out);
  sim::write_file_atomically((out / "scores.csv").string(),
                             score_table_csv(mode, score_rows(result.scenes)));
  result.summary =
      summary_json(label, policy_name, mode, result.scenes, 0, result.wall_seconds, jobs);
  sim::write_file_atomically((out / "summary.json").string(), result.summary.dump(2) + "\n");
  result.table = summary_table(label, policy_name, mode, result.scenes, result.wall_seconds);
  // After the scores: a cache that cannot be written fails the command but loses no result.
  if (references) references->save();
  return result;
}

}  // namespace s2sim::policy
