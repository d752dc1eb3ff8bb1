#include "s2sim/scenarios/split_generation.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>

#include <s2sim/maps/map_store.h>
#include <s2sim/scenarios/demand.h>
#include <s2sim/scenarios/scene_codec.h>
#include <s2sim/scenarios/scene_store.h>
#include <s2sim/scenarios/traffic_run.h>
#include <s2sim/sim/input_error.h>
#include <s2sim/sim/version.h>
#include <s2sim/sim/worker_pool.h>

namespace s2sim::scenarios {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr char kLogFileMagic[8] = {'S', '2', 'S', 'L', 'O', 'G', '0', '2'};

void put_u64(std::ostream& out, std::uint64_t v) {
  char b[8];
  for (int i = 0; i < 8; ++i) b[i] = static_cast<char>(v >> (8 * i));
  out.write(b, 8);
}

std::uint64_t get_u64(std::istream& in, const std::string& file) {
  unsigned char b[8];
  if (!in.read(reinterpret_cast<char*>(b), 8)) {
    throw std::runtime_error(file + ": truncated worker output");
  }
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(b[i]) << (8 * i);
  return v;
}

void put_string(std::ostream& out, std::string_view s) {
  put_u64(out, s.size());
  out.write(s.data(), static_cast<std::streamsize>(s.size()));
}

std::string get_string(std::istream& in, const std::string& file) {
  const std::uint64_t n = get_u64(in, file);
  if (n > (std::uint64_t{1} << 32)) throw std::runtime_error(file + ": corrupt worker output");
  std::string s(n, '\0');
  if (!in.read(s.data(), static_cast<std::streamsize>(n))) {
    throw std::runtime_error(file + ": truncated worker output");
  }
  return s;
}

// What a worker hands back for one log.
struct LogResult {
  MiningCounts counts;
  std::string sumo_version;
  std::vector<std::string> encoded_scenes;               // the scenes the filter stage kept
  std::map<std::string, std::uint64_t> dropped_by_rule;  // by the filter stage
  std::uint64_t not_assessed = 0;
};

void write_log_result(const std::string& file, const LogResult& r) {
  std::ofstream out(file, std::ios::binary);
  out.write(kLogFileMagic, sizeof kLogFileMagic);
  for (const std::size_t v : {r.counts.candidates, r.counts.kept, r.counts.not_moving,
                              r.counts.incident, r.counts.off_drivable, r.counts.hits_static}) {
    put_u64(out, v);
  }
  put_string(out, r.sumo_version);
  put_u64(out, r.encoded_scenes.size());
  for (const auto& s : r.encoded_scenes) put_string(out, s);
  put_u64(out, r.not_assessed);
  put_u64(out, r.dropped_by_rule.size());
  for (const auto& [rule, count] : r.dropped_by_rule) {
    put_string(out, rule);
    put_u64(out, count);
  }
  out.flush();
  if (!out) throw std::runtime_error(file + ": cannot write worker output");
}

LogResult read_log_result(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  char magic[sizeof kLogFileMagic];
  if (!in.read(magic, sizeof magic) || std::memcmp(magic, kLogFileMagic, sizeof magic) != 0) {
    throw std::runtime_error(file + ": missing or foreign worker output");
  }
  LogResult r;
  for (std::size_t* v : {&r.counts.candidates, &r.counts.kept, &r.counts.not_moving,
                         &r.counts.incident, &r.counts.off_drivable, &r.counts.hits_static}) {
    *v = static_cast<std::size_t>(get_u64(in, file));
  }
  r.sumo_version = get_string(in, file);
  const std::uint64_t n = get_u64(in, file);
  r.encoded_scenes.reserve(static_cast<std::size_t>(n));
  for (std::uint64_t i = 0; i < n; ++i) r.encoded_scenes.push_back(get_string(in, file));
  r.not_assessed = get_u64(in, file);
  const std::uint64_t rules = get_u64(in, file);
  for (std::uint64_t i = 0; i < rules; ++i) {
    std::string rule = get_string(in, file);
    r.dropped_by_rule[rule] = get_u64(in, file);
  }
  return r;
}

std::string format_duration(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%ld:%02ld", s / 60, s % 60);
  return buffer;
}

constexpr std::string_view kWorkPrefix = ".s2sim-generate-";

// Which of a log's mined scenes pass the filter stage: whole bursts in progressive order until
// `until_passed` scenes passed (0: all). Counts drops and unassessed scenes into `r`.
std::vector<bool> apply_filter_stage(const std::vector<Scene>& scenes, const maps::Map& map,
                                     const MiningSettings& mining, const SceneFilterStage& filter,
                                     std::size_t until_passed, LogResult& r) {
  if (!filter) return std::vector<bool>(scenes.size(), true);
  // Bursts in time order: (burst start, ego) -> scene indices.
  std::map<std::pair<std::int64_t, std::string>, std::vector<std::size_t>> by_burst;
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    by_burst[{burst_start_us(scenes[i].t0_us, mining), scenes[i].ego_vehicle_id}].push_back(i);
  }
  std::vector<const std::vector<std::size_t>*> bursts;
  for (const auto& [key, members] : by_burst) bursts.push_back(&members);
  std::vector<bool> keep(scenes.size(), false);
  std::size_t passed = 0, assessed = 0;
  for (const std::size_t b : progressive_order(bursts.size())) {
    if (until_passed > 0 && passed >= until_passed) break;
    for (const std::size_t i : *bursts[b]) {
      ++assessed;
      const std::string rule = filter(scenes[i], map);
      if (rule.empty()) {
        keep[i] = true;
        ++passed;
      } else {
        ++r.dropped_by_rule[rule];
      }
    }
  }
  r.not_assessed = scenes.size() - assessed;
  return keep;
}

// In the worker process of log `log`: its scenes through the filter stage, to `out_file`.
void run_log_job(const LogSpec& log, const maps::Map& map, const MiningSettings& mining,
                 const SceneFilterStage& filter, std::size_t filter_until_passed,
                 const std::string& out_file) {
  LogResult r;
  const std::vector<Scene> scenes =
      generate_log_scenes(log, map, mining, &r.counts, &r.sumo_version);
  const std::vector<bool> keep =
      apply_filter_stage(scenes, map, mining, filter, filter_until_passed, r);
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    if (keep[i]) r.encoded_scenes.push_back(encode_scene(scenes[i]));
  }
  write_log_result(out_file, r);
}

// "candidates=N kept=N not_moving=N ... selected=N" then "dropped.<rule>=N" per filter rule.
std::string generation_counts_text(const GenerationReport& r) {
  std::ostringstream out;
  out << "candidates=" << r.counts.candidates << " mined=" << r.counts.kept
      << " not_moving=" << r.counts.not_moving << " incident=" << r.counts.incident
      << " off_drivable=" << r.counts.off_drivable << " hits_static=" << r.counts.hits_static
      << " not_assessed=" << r.not_assessed << " passed=" << r.mined;
  for (const auto& [rule, count] : r.dropped_by_rule) out << " dropped." << rule << "=" << count;
  return out.str();
}

}  // namespace

RecordedLog run_log_traffic(const LogSpec& log, const maps::Map& map) {
  const Demand demand = generate_demand(map, log.demand, log.seed, log.duration_s);
  TrafficRunInputs inputs;
  inputs.log_name = log.name;
  inputs.map_name = log.map_name;
  inputs.net_file = log.net_file;
  inputs.routes_xml = demand.routes_xml;
  inputs.static_obstacles = demand.static_obstacles;
  inputs.closed_lanes = demand.closed_lanes;
  inputs.additional_files = demand.additional_files;
  inputs.walks = demand.walks;
  inputs.seed = log.seed;
  inputs.duration_s = log.duration_s;
  return run_traffic(inputs);
}

std::vector<Scene> generate_log_scenes(const LogSpec& log, const MiningSettings& mining,
                                       MiningCounts* counts, std::string* sumo_version_out) {
  const maps::LoadedMap loaded = maps::load_map(log.net_file);
  return generate_log_scenes(log, loaded.map, mining, counts, sumo_version_out);
}

std::vector<Scene> generate_log_scenes(const LogSpec& log, const maps::Map& map,
                                       const MiningSettings& mining, MiningCounts* counts,
                                       std::string* sumo_version_out) {
  const RecordedLog recorded = run_log_traffic(log, map);
  if (sumo_version_out) *sumo_version_out = recorded.sumo_version;
  return mine_scenes(recorded, map, mining, counts);
}

std::vector<std::size_t> progressive_order(std::size_t count) {
  std::size_t bits = 0;
  while ((std::size_t{1} << bits) < count) ++bits;
  std::vector<std::size_t> order;
  order.reserve(count);
  for (std::size_t k = 0; k < (std::size_t{1} << bits); ++k) {
    std::size_t reversed = 0;
    for (std::size_t b = 0; b < bits; ++b) reversed |= ((k >> b) & 1u) << (bits - 1 - b);
    if (reversed < count) order.push_back(reversed);
  }
  return order;
}

std::vector<std::size_t> scene_quotas(const std::vector<std::size_t>& available,
                                      std::size_t target) {
  std::vector<std::size_t> quota(available.size(), 0);
  std::size_t total = 0;
  for (const std::size_t a : available) total += a;
  std::size_t remaining = std::min(target, total);
  while (remaining > 0) {
    std::vector<std::size_t> open;
    for (std::size_t i = 0; i < available.size(); ++i) {
      if (quota[i] < available[i]) open.push_back(i);
    }
    const std::size_t share = remaining / open.size();
    if (share == 0) {
      for (std::size_t k = 0; k < remaining; ++k) ++quota[open[k]];
      break;
    }
    for (const std::size_t i : open) {
      const std::size_t give = std::min(share, available[i] - quota[i]);
      quota[i] += give;
      remaining -= give;
    }
  }
  return quota;
}

std::vector<std::size_t> evenly_spaced(std::size_t count, std::size_t quota) {
  std::vector<std::size_t> out;
  if (count == 0) return out;
  quota = std::min(quota, count);
  for (std::size_t k = 0; k < quota; ++k) out.push_back(((2 * k + 1) * count) / (2 * quota));
  return out;
}

std::vector<std::size_t> select_bursts(const std::vector<std::size_t>& burst_sizes,
                                       std::size_t quota) {
  std::vector<std::size_t> keep(burst_sizes.size(), 0);
  std::size_t total = 0;
  for (const std::size_t b : burst_sizes) total += b;
  if (quota >= total) return burst_sizes;
  // The fewest evenly spaced bursts that hold the quota.
  std::vector<std::size_t> picks;
  std::size_t held = 0;
  // No fewer than quota / (largest burst) bursts can hold the quota.
  const std::size_t largest = *std::max_element(burst_sizes.begin(), burst_sizes.end());
  for (std::size_t k = std::min(burst_sizes.size(), quota / largest); k <= burst_sizes.size();
       ++k) {
    picks = evenly_spaced(burst_sizes.size(), k);
    held = 0;
    for (const std::size_t p : picks) held += burst_sizes[p];
    if (held >= quota) break;
  }
  for (const std::size_t p : picks) keep[p] = burst_sizes[p];
  // Trim the surplus (less than one burst unless the first guess overshot) from the ends of the
  // last chosen bursts, whole bursts only when every burst is down to one scene.
  std::size_t surplus = held - quota;
  for (int pass = 0; pass < 2; ++pass) {
    for (auto it = picks.rbegin(); surplus > 0 && it != picks.rend(); ++it) {
      const std::size_t drop = std::min(surplus, pass == 0 ? keep[*it] - 1 : keep[*it]);
      keep[*it] -= drop;
      surplus -= drop;
    }
  }
  return keep;
}

GenerationReport generate_split(const SplitDefinition& split, const GenerationOptions& options) {
  const auto start = Clock::now();
  if (options.output_file.empty()) throw std::logic_error("generate_split: no output file");
  if (!options.replace_existing && fs::exists(options.output_file)) {
    throw InputError(options.output_file +
                     ": a scene store already exists; pass --force to replace it (its scenes, "
                     "also any imported ones, are lost)");
  }
  const fs::path out_path(options.output_file);
  const std::string out_dir =
      out_path.has_parent_path() ? out_path.parent_path().string() : std::string(".");
  // Interrupts are caught from here on, so that Ctrl-C while a big map is imported (LuST: 8 s
  // without the compiled-map cache) also ends in the clean "nothing was written" error.
  sim::InterruptGuard interrupts;
  const std::string interrupted_message =
      split.name + ": generation interrupted; nothing was written";
  const auto stop_if_interrupted = [&] {
    if (interrupts.interrupted()) throw InputError(interrupted_message);
  };
  // Every map once, before forking: the workers share it (copy-on-write) instead of loading it
  // per log.
  std::map<std::string, maps::LoadedMap> loaded_maps;
  for (const LogSpec& log : split.logs) {
    stop_if_interrupted();
    if (!loaded_maps.count(log.net_file)) {
      loaded_maps.emplace(log.net_file, maps::load_map(log.net_file));
    }
  }
  stop_if_interrupted();
  sim::WorkDirectory work(out_dir, kWorkPrefix);
  const std::size_t n = split.logs.size();
  const std::size_t filter_until_passed = options.filter_until_passed > 0 || n == 0
                                              ? options.filter_until_passed
                                              : 2 * ((split.target_scenes + n - 1) / n);
  const auto result_file = [&](std::size_t i) { return sim::worker_output_file(work.path(), i); };

  GenerationReport report;
  report.logs = n;
  std::size_t done = 0, mined = 0;
  const auto show_progress = [&] {
    if (!options.progress) return;
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    const double rate = elapsed > 0 ? static_cast<double>(mined) / elapsed : 0.0;
    const double eta = done > 0 ? elapsed * static_cast<double>(n - done) / done : 0.0;
    std::fprintf(stderr, "\r%s: logs %zu/%zu, %zu scenes, %.0f scenes/s, ETA %s   ",
                 split.name.c_str(), done, n, mined, rate, format_duration(eta).c_str());
    std::fflush(stderr);
  };
  sim::WorkerPoolJobs jobs;
  jobs.count = n;
  jobs.processes = options.jobs;
  jobs.work_directory = work.path();
  jobs.interrupted_message = interrupted_message;
  jobs.job_name = [&](std::size_t i) { return split.logs[i].name; };
  jobs.run = [&](std::size_t i, const std::string& out_file) {
    const LogSpec& log = split.logs[i];
    run_log_job(log, loaded_maps.at(log.net_file).map, split.mining, options.filter,
                filter_until_passed, out_file);
  };
  jobs.finished = [&](std::size_t, const std::string& file) {
    ++done;
    std::ifstream in(file, std::ios::binary);
    in.seekg(static_cast<std::streamoff>(sizeof kLogFileMagic + 6 * 8));
    std::ignore = get_string(in, file);  // the SUMO version
    mined += static_cast<std::size_t>(get_u64(in, file));
    show_progress();
  };
  sim::run_worker_pool(jobs, interrupts);
  if (options.progress) std::fprintf(stderr, "\n");

  // Pass 1: counts and (t0, token) of every scene the filter stage kept.
  struct Candidate {
    std::int64_t burst_us;
    std::string ego;
    std::int64_t t0_us;
    std::string token;
    std::size_t file_index;
    auto key() const { return std::tie(burst_us, ego, t0_us, token); }
  };
  std::vector<std::vector<Candidate>> passing(n);
  for (std::size_t i = 0; i < n; ++i) {
    const LogResult r = read_log_result(result_file(i));
    report.counts += r.counts;
    if (report.sumo_version.empty()) report.sumo_version = r.sumo_version;
    report.not_assessed += static_cast<std::size_t>(r.not_assessed);
    for (const auto& [rule, count] : r.dropped_by_rule) {
      report.dropped_by_rule[rule] += static_cast<std::size_t>(count);
      report.dropped_by_filter_stage += static_cast<std::size_t>(count);
    }
    for (std::size_t k = 0; k < r.encoded_scenes.size(); ++k) {
      const Scene scene = decode_scene(r.encoded_scenes[k], result_file(i));
      passing[i].push_back({burst_start_us(scene.t0_us, split.mining), scene.ego_vehicle_id,
                            scene.t0_us, scene.token, k});
    }
    std::sort(passing[i].begin(), passing[i].end(),
              [](const Candidate& a, const Candidate& b) { return a.key() < b.key(); });
    report.mined += passing[i].size();
  }
  std::vector<std::size_t> available;
  for (const auto& p : passing) available.push_back(p.size());
  const std::vector<std::size_t> quotas = scene_quotas(available, split.target_scenes);

  // Pass 2: write the selected scenes.
  StoreMetadata metadata;
  metadata.split_name = split.name;
  metadata.definition_hash = split.definition_hash;
  metadata.s2sim_version = std::string(kVersion) + " (" + kGitRevision + ")";
  metadata.sumo_version = report.sumo_version;
  metadata.generation_counts = generation_counts_text(report);
  SceneStoreWriter writer(options.output_file, metadata);
  for (std::size_t i = 0; i < n; ++i) {
    if (quotas[i] == 0) continue;
    const LogResult r = read_log_result(result_file(i));
    // Bursts: runs of scenes of one ego in one burst window (0.5 s apart after the filters).
    const std::vector<Candidate>& c = passing[i];
    std::vector<std::size_t> burst_first, burst_sizes;
    for (std::size_t k = 0; k < c.size(); ++k) {
      const bool same = k > 0 && c[k].burst_us == c[k - 1].burst_us && c[k].ego == c[k - 1].ego &&
                        c[k].t0_us == c[k - 1].t0_us + 5 * kSampleInterval_us;
      if (!same) {
        burst_first.push_back(k);
        burst_sizes.push_back(0);
      }
      ++burst_sizes.back();
    }
    const std::vector<std::size_t> keep = select_bursts(burst_sizes, quotas[i]);
    for (std::size_t b = 0; b < keep.size(); ++b) {
      for (std::size_t k = burst_first[b]; k < burst_first[b] + keep[b]; ++k) {
        const std::string& bytes = r.encoded_scenes[c[k].file_index];
        writer.add_encoded(decode_scene(bytes, result_file(i)), bytes);
      }
    }
  }
  report.scenes = writer.size();
  report.split_hash = writer.commit();
  report.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return report;
}

}  // namespace s2sim::scenarios
