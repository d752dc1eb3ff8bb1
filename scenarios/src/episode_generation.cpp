#include "s2sim/scenarios/episode_generation.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include <s2sim/maps/map_store.h>
#include <s2sim/scenarios/episode_store.h>
#include <s2sim/scenarios/scene_store.h>
#include <s2sim/scenarios/split_generation.h>
#include <s2sim/scenarios/sumo_session.h>
#include <s2sim/sim/input_error.h>
#include <s2sim/sim/version.h>
#include <s2sim/sim/worker_pool.h>

namespace s2sim::scenarios {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr std::string_view kWorkPrefix = ".s2sim-episodes-";

// A worker's output: per scene of its log, (token, real horizon, encoded episode log).
struct EncodedEpisode {
  std::string token;
  double horizon_s = 0.0;
  std::string bytes;
};

void put_string(std::ostream& out, std::string_view s) {
  const std::uint64_t n = s.size();
  out.write(reinterpret_cast<const char*>(&n), sizeof n);
  out.write(s.data(), static_cast<std::streamsize>(s.size()));
}

std::string get_string(std::istream& in, const std::string& file) {
  std::uint64_t n = 0;
  if (!in.read(reinterpret_cast<char*>(&n), sizeof n) || n > (std::uint64_t{1} << 32)) {
    throw std::runtime_error(file + ": truncated or corrupt worker output");
  }
  std::string s(static_cast<std::size_t>(n), '\0');
  if (!in.read(s.data(), static_cast<std::streamsize>(n))) {
    throw std::runtime_error(file + ": truncated worker output");
  }
  return s;
}

void write_episodes(const std::string& file, const std::vector<EncodedEpisode>& episodes) {
  std::ofstream out(file, std::ios::binary);
  const std::uint64_t n = episodes.size();
  out.write(reinterpret_cast<const char*>(&n), sizeof n);
  for (const EncodedEpisode& e : episodes) {
    put_string(out, e.token);
    out.write(reinterpret_cast<const char*>(&e.horizon_s), sizeof e.horizon_s);
    put_string(out, e.bytes);
  }
  out.flush();
  if (!out) throw std::runtime_error(file + ": cannot write worker output");
}

std::vector<EncodedEpisode> read_episodes(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::uint64_t n = 0;
  if (!in.read(reinterpret_cast<char*>(&n), sizeof n)) {
    throw std::runtime_error(file + ": missing worker output");
  }
  std::vector<EncodedEpisode> out;
  for (std::uint64_t i = 0; i < n; ++i) {
    EncodedEpisode e;
    e.token = get_string(in, file);
    if (!in.read(reinterpret_cast<char*>(&e.horizon_s), sizeof e.horizon_s)) {
      throw std::runtime_error(file + ": truncated worker output");
    }
    e.bytes = get_string(in, file);
    out.push_back(std::move(e));
  }
  return out;
}

std::string format_duration(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%ld:%02ld", s / 60, s % 60);
  return buffer;
}

}  // namespace

EpisodeGenerationReport generate_episode_logs(const std::string& scene_store_file,
                                              const SplitDefinition& split,
                                              const EpisodeGenerationOptions& options) {
  const auto start = Clock::now();
  if (options.output_file.empty()) throw std::logic_error("generate_episode_logs: no output file");
  if (!(options.horizon_s >= 5.0) || options.horizon_s > 3600.0) {
    throw InputError("--horizon: " + std::to_string(options.horizon_s) +
                     " s is outside 5..3600 s (a scene already holds 5 s)");
  }
  if (!options.replace_existing && fs::exists(options.output_file)) {
    throw InputError(options.output_file +
                     ": an episode store already exists; pass --force to replace it");
  }
  // The scene list, then the store is closed: the workers open their own connection (an SQLite
  // connection must not cross a fork).
  StoreMetadata scene_metadata;
  std::vector<std::pair<std::string, std::vector<std::string>>> logs;  // log -> tokens
  {
    const SceneStore store = SceneStore::open(scene_store_file);
    scene_metadata = store.metadata();
    if (scene_metadata.definition_hash != split.definition_hash) {
      throw InputError(scene_store_file + ": generated from another version of the split " +
                       split.name + " (" + split.file +
                       "): its logs cannot be re-run; regenerate the split first");
    }
    for (const SceneSummary& s : store.list()) {
      if (logs.empty() || logs.back().first != s.log_name) logs.push_back({s.log_name, {}});
      logs.back().second.push_back(s.token);
    }
  }
  std::map<std::string, const LogSpec*> spec_of;
  for (const LogSpec& log : split.logs) spec_of[log.name] = &log;
  for (const auto& [name, tokens] : logs) {
    if (!spec_of.count(name)) {
      throw InputError(scene_store_file + ": scene " + tokens.front() + " is of log " + name +
                       ", which the split definition " + split.file +
                       " does not have (an imported scene?)");
    }
  }

  sim::InterruptGuard interrupts;
  const std::string interrupted_message =
      split.name + ": episode generation interrupted; nothing was written";
  std::map<std::string, maps::LoadedMap> loaded_maps;
  for (const auto& [name, tokens] : logs) {
    if (interrupts.interrupted()) throw InputError(interrupted_message);
    const std::string& net = spec_of.at(name)->net_file;
    if (!loaded_maps.count(net)) loaded_maps.emplace(net, maps::load_map(net));
  }
  const fs::path out_path(options.output_file);
  sim::WorkDirectory work(
      out_path.has_parent_path() ? out_path.parent_path().string() : std::string("."), kWorkPrefix);

  EpisodeStoreMetadata metadata;
  metadata.split_name = scene_metadata.split_name;
  metadata.split_hash = scene_metadata.split_hash;
  metadata.horizon_s = options.horizon_s;
  metadata.s2sim_version = std::string(kVersion) + " (" + kGitRevision + ")";
  metadata.sumo_version = sumo_version();
  EpisodeStoreWriter writer(options.output_file, metadata);

  EpisodeGenerationReport report;
  report.logs = logs.size();
  double horizon_sum = 0.0;
  std::size_t done = 0;
  sim::WorkerPoolJobs jobs;
  jobs.count = logs.size();
  jobs.processes = options.jobs;
  jobs.work_directory = work.path();
  jobs.interrupted_message = interrupted_message;
  jobs.job_name = [&](std::size_t i) { return logs[i].first; };
  jobs.run = [&](std::size_t i, const std::string& out_file) {
    const LogSpec& log = *spec_of.at(logs[i].first);
    const maps::Map& map = loaded_maps.at(log.net_file).map;
    const RecordedLog recorded = run_log_traffic(log, map);
    const SceneStore store = SceneStore::open(scene_store_file);
    std::vector<EncodedEpisode> out;
    for (const std::string& token : logs[i].second) {
      const Scene scene = store.load(token);
      const EpisodeLog episode = cut_episode_log(recorded, map, split.mining, scene.ego_vehicle_id,
                                                 scene.t0_us, options.horizon_s);
      check_episode_matches_scene(episode, scene, scene_store_file);
      out.push_back({token, episode.horizon_s(), encode_episode_log(episode)});
    }
    write_episodes(out_file, out);
  };
  jobs.collect = [&](std::size_t, const std::string& file) {
    for (const EncodedEpisode& e : read_episodes(file)) {
      writer.add_encoded(e.token, e.horizon_s, e.bytes);
      horizon_sum += e.horizon_s;
      if (e.horizon_s < options.horizon_s - 1e-9) ++report.shorter_than_horizon;
    }
    std::error_code ec;
    fs::remove(file, ec);  // navtest's episodes need not sit twice on disk
  };
  jobs.finished = [&](std::size_t, const std::string&) {
    ++done;
    if (!options.progress) return;
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    const double eta = elapsed * static_cast<double>(logs.size() - done) / done;
    std::fprintf(stderr, "\r%s: logs %zu/%zu, ETA %s   ", split.name.c_str(), done, logs.size(),
                 format_duration(eta).c_str());
    std::fflush(stderr);
  };
  sim::run_worker_pool(jobs, interrupts);
  if (options.progress) std::fprintf(stderr, "\n");
  report.episodes = writer.size();
  report.mean_horizon_s = report.episodes > 0 ? horizon_sum / report.episodes : 0.0;
  report.file_bytes = writer.commit();
  report.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return report;
}

}  // namespace s2sim::scenarios
