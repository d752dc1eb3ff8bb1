#include "s2sim/eval/run_merge.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include <s2sim/eval/run_folder.h>
#include <s2sim/eval/shard.h>
#include <s2sim/scenarios/scene_store.h>
#include <s2sim/scoring/aggregation.h>
#include <s2sim/sim/atomic_file.h>
#include <s2sim/sim/input_error.h>
#include <s2sim/sim/json_input.h>

namespace s2sim::eval {
namespace {

namespace fs = std::filesystem;
namespace ji = s2sim::json_input;
using nlohmann::ordered_json;

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A JSON file in its own key order (parse_file checks it first and names the file on errors);
// the merged manifest keeps the parts' order, so it is the unsharded run's byte for byte.
ordered_json read_ordered(const fs::path& p) {
  ji::parse_file(p.string());
  return ordered_json::parse(read_bytes(p));
}

// The first field where two manifests differ, as "PATH: A has X, B has Y"; "" when equal.
std::string first_difference(const ordered_json& a, const ordered_json& b, const std::string& path,
                             const std::string& a_name, const std::string& b_name) {
  if (a.is_object() && b.is_object()) {
    for (const auto& [key, value] : a.items()) {
      if (!b.contains(key)) return path + key + ": missing in " + b_name;
      const std::string d = first_difference(value, b[key], path + key + ".", a_name, b_name);
      if (!d.empty()) return d;
    }
    for (const auto& [key, value] : b.items()) {
      if (!a.contains(key)) return path + key + ": missing in " + a_name;
    }
    return "";
  }
  if (a == b) return "";
  const std::string where = path.empty() ? "manifest" : path.substr(0, path.size() - 1);
  return where + ": " + a_name + " has " + a.dump() + ", " + b_name + " has " + b.dump();
}

std::size_t count_field(const ordered_json& shard, const char* key, const std::string& where) {
  if (!shard.contains(key) || !shard[key].is_number_unsigned()) {
    throw InputError(where + "." + key + ": expected a non-negative integer");
  }
  return shard[key].get<std::size_t>();
}

struct Part {
  std::string dir;
  ordered_json manifest;  // as written, "run" and "shard" included
  ordered_json identity;  // without "run" and "shard"
  Shard shard;
  std::size_t scenes = 0;
};

Part read_part(const std::string& dir) {
  Part p;
  p.dir = dir;
  const fs::path manifest_path = fs::path(dir) / "manifest.json";
  if (!fs::is_directory(dir)) throw InputError(dir + ": no such part folder");
  if (!fs::exists(manifest_path)) throw InputError(dir + ": not a run folder (no manifest.json)");
  p.manifest = read_ordered(manifest_path);
  const std::string file = manifest_path.string();
  if (!p.manifest.is_object() || !p.manifest.contains("shard") ||
      !p.manifest["shard"].is_object()) {
    throw InputError(dir + ": not a part of a sharded run (" + file +
                     " has no shard; make parts with s2sim eval --shard I/N)");
  }
  const ordered_json& shard = p.manifest["shard"];
  p.shard.index = count_field(shard, "index", file + ".shard");
  p.shard.count = count_field(shard, "count", file + ".shard");
  p.scenes = count_field(shard, "scenes", file + ".shard");
  if (p.shard.count == 0 || p.shard.index >= p.shard.count) {
    throw InputError(file + ".shard: index " + std::to_string(p.shard.index) + " of " +
                     std::to_string(p.shard.count) + " shards");
  }
  p.identity = p.manifest;
  p.identity.erase("run");
  p.identity.erase("shard");
  if (!fs::exists(fs::path(dir) / "summary.json")) {
    throw InputError(dir + ": shard " + shard_name(p.shard) +
                     " is unfinished (no summary.json); finish it with its s2sim eval command "
                     "and --resume");
  }
  return p;
}

// The parts in shard order, checked to be all shards of one run, each once.
std::vector<Part> read_parts(const std::vector<std::string>& dirs) {
  if (dirs.empty()) throw InputError("merge: no part folders given");
  std::vector<Part> parts;
  for (const std::string& d : dirs) parts.push_back(read_part(d));
  const Part& first = parts.front();
  std::map<std::size_t, const Part*> by_index;
  for (const Part& p : parts) {
    const std::string diff = first_difference(first.identity, p.identity, "", first.dir, p.dir);
    if (!diff.empty()) {
      throw InputError(p.dir + ": not a part of the same run as " + first.dir + ": " + diff);
    }
    if (p.shard.count != first.shard.count) {
      throw InputError(p.dir + ": shard " + shard_name(p.shard) + ", but " + first.dir +
                       " is shard " + shard_name(first.shard) +
                       " (parts of one run have the same N)");
    }
    const auto [it, added] = by_index.emplace(p.shard.index, &p);
    if (!added) {
      throw InputError(p.dir + ": shard " + shard_name(p.shard) + " is also " + it->second->dir +
                       " (each shard once)");
    }
  }
  std::string missing;
  for (std::size_t i = 0; i < first.shard.count; ++i) {
    if (!by_index.count(i)) missing += (missing.empty() ? "" : ", ") + std::to_string(i);
  }
  if (!missing.empty()) {
    throw InputError("merge: shard" +
                     std::string(missing.find(',') == std::string::npos ? " " : "s ") + missing +
                     " of " + std::to_string(first.shard.count) +
                     " missing (the run's parts: s2sim eval --shard I/" +
                     std::to_string(first.shard.count) + " for every I)");
  }
  std::vector<Part> ordered;
  for (const auto& [index, part] : by_index) ordered.push_back(*part);
  return ordered;
}

// The scenes the run selected, in split order (what run_evaluation selects before sharding).
std::vector<scenarios::SceneSummary> selected_scenes(const scenarios::SceneStore& store,
                                                     const ordered_json& split,
                                                     const std::string& where) {
  std::vector<scenarios::SceneSummary> all = store.list();
  const ordered_json& selection = split.value("selection", ordered_json::object());
  if (selection.contains("tokens") && selection["tokens"].is_array()) {
    std::set<std::string> wanted;
    for (const auto& t : selection["tokens"]) wanted.insert(t.get<std::string>());
    std::erase_if(all, [&](const scenarios::SceneSummary& s) { return !wanted.count(s.token); });
  }
  const std::size_t limit = selection.value("limit", std::size_t{0});
  if (limit > 0 && all.size() > limit) all.resize(limit);
  const std::size_t recorded = split.value("scenes", std::size_t{0});
  if (all.size() != recorded) {
    throw InputError(where + ".split.scenes: the run selected " + std::to_string(recorded) +
                     " scenes, " + store.path() + " now gives " + std::to_string(all.size()));
  }
  return all;
}

// Writes `value` into the SubScores field that a scores.csv column holds.
void set_column(scoring::SubScores& s, std::string_view column, double value) {
  for (const auto& f : scoring::sub_score_fields()) {
    if (f.name == column) {
      s.*f.member = value;
      return;
    }
  }
  throw std::logic_error("merge: no SubScores field for column " + std::string(column));
}

// What a finished part adds to the merged run: its scenes (scores, trajectories, reasons) and
// its timing.
struct PartResults {
  std::map<std::string, SceneResult> scenes;
  double wall_s = 0.0;
  std::size_t resumed = 0;
  int jobs = 0;
};

PartResults read_part_results(const Part& part) {
  PartResults out;
  const RunFolder run = read_run_folder(part.dir);
  const auto trajectories = read_run_trajectories(run);
  const std::string summary_file = (fs::path(part.dir) / "summary.json").string();
  const nlohmann::json summary = ji::parse_file(summary_file);
  std::map<std::string, std::string> reasons;
  const nlohmann::json& invalid = ji::array_value(
      ji::field(summary, "invalid_scenes", summary_file), summary_file + ".invalid_scenes");
  for (std::size_t i = 0; i < invalid.size(); ++i) {
    const std::string where = summary_file + ".invalid_scenes[" + std::to_string(i) + "]";
    reasons[ji::string_value(ji::field(invalid[i], "token", where), where + ".token")] =
        ji::string_value(ji::field(invalid[i], "reason", where), where + ".reason");
  }
  const nlohmann::json& timing = ji::field(summary, "timing", summary_file);
  const std::string tw = summary_file + ".timing";
  out.wall_s = ji::finite_number(ji::field(timing, "wall_s", tw), tw + ".wall_s");
  out.resumed = static_cast<std::size_t>(
      ji::finite_number(ji::field(timing, "resumed_scenes", tw), tw + ".resumed_scenes"));
  out.jobs = static_cast<int>(ji::finite_number(ji::field(timing, "jobs", tw), tw + ".jobs"));
  // Plan times are kept per run, not per scene: every scene gets its part's mean, so the
  // merged mean is the scene-weighted mean of the parts'.
  const double plan_s =
      1e-3 * ji::finite_number(ji::field(timing, "mean_plan_ms", tw), tw + ".mean_plan_ms");
  for (const RunRow& row : run.rows) {
    SceneResult r;
    r.token = row.token;
    r.valid = row.valid;
    for (std::size_t c = 0; c < run.columns.size(); ++c) {
      set_column(r.scores, run.columns[c], row.values[c]);
    }
    if (const auto it = reasons.find(row.token); it != reasons.end()) r.reason = it->second;
    if (const auto it = trajectories.find(row.token); it != trajectories.end()) {
      r.poses = it->second.poses;
      r.interval_s = it->second.interval_s;
    } else {
      throw InputError(run.dir + "/trajectories.json: no trajectory for scene " + row.token);
    }
    r.plan_seconds = plan_s;
    out.scenes.emplace(row.token, std::move(r));
  }
  if (out.scenes.size() != part.scenes) {
    throw InputError(part.dir + ": scores.csv has " + std::to_string(out.scenes.size()) +
                     " scenes, its manifest.json's shard " + std::to_string(part.scenes));
  }
  return out;
}

// The merged folder may be new, empty, hold only the parts (MPI puts them in RUN/parts), or be
// an earlier merge of this same run (after a part was resumed).
void check_out_dir(const fs::path& out, const ordered_json& identity,
                   const std::vector<Part>& parts) {
  if (out.empty()) throw InputError("merge --out: no run folder given");
  const fs::path out_abs = fs::weakly_canonical(fs::absolute(out));
  for (const Part& p : parts) {
    if (fs::weakly_canonical(fs::absolute(p.dir)) == out_abs) {
      throw InputError(out.string() + ": is the part folder of shard " + shard_name(p.shard) +
                       "; merge into another --out");
    }
  }
  if (!fs::exists(out)) return;
  if (!fs::is_directory(out)) throw InputError(out.string() + ": exists and is not a folder");
  const fs::path manifest = out / "manifest.json";
  if (fs::exists(manifest)) {
    ordered_json previous = read_ordered(manifest);
    if (previous.is_object()) previous.erase("run");
    const std::string diff = first_difference(previous, identity, "", out.string(), "the parts");
    if (!diff.empty()) {
      throw InputError(out.string() + ": already holds another run (" + diff +
                       "); choose another --out");
    }
    return;
  }
  for (const auto& entry : fs::directory_iterator(out)) {
    if (entry.path().filename() != "parts") {
      throw InputError(out.string() + ": not empty and not a run folder (holds " +
                       entry.path().filename().string() + "); choose another --out");
    }
  }
}

void copy_aux(const Part& part, const fs::path& out) {
  const fs::path aux = fs::path(part.dir) / "aux";
  if (!fs::is_directory(aux)) return;
  fs::create_directories(out / "aux");
  for (const auto& entry : fs::directory_iterator(aux)) {
    fs::copy_file(entry.path(), out / "aux" / entry.path().filename(),
                  fs::copy_options::overwrite_existing);
  }
}

}  // namespace

EvaluationResult merge_run_parts(const std::vector<std::string>& part_dirs,
                                 const std::string& out_dir) {
  const std::vector<Part> parts = read_parts(part_dirs);
  const Part& first = parts.front();
  const std::string first_manifest = (fs::path(first.dir) / "manifest.json").string();
  const fs::path out(out_dir);
  check_out_dir(out, first.identity, parts);

  const ordered_json& split = first.identity.value("split", ordered_json::object());
  const std::string store_path = split.value("store", std::string());
  const std::string split_hash = split.value("hash", std::string());
  const scenarios::SceneStore store = scenarios::SceneStore::open(store_path);
  if (store.metadata().split_hash != split_hash) {
    throw InputError(store_path + ": the split changed since the parts were made (hash " +
                     store.metadata().split_hash + ", the parts have " + split_hash + ")");
  }
  const std::vector<scenarios::SceneSummary> scenes = selected_scenes(store, split, first_manifest);
  const std::vector<std::size_t> shard_of = shard_assignment(scenes, first.shard.count);

  std::vector<PartResults> results;
  for (const Part& p : parts) results.push_back(read_part_results(p));

  EvaluationResult merged;
  merged.scenes.reserve(scenes.size());
  std::vector<std::size_t> taken(parts.size(), 0);
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    const scenarios::SceneSummary& s = scenes[i];
    PartResults& from = results[shard_of[i]];
    const auto it = from.scenes.find(s.token);
    if (it == from.scenes.end()) {
      throw InputError(parts[shard_of[i]].dir + ": shard " + shard_name(parts[shard_of[i]].shard) +
                       " has no scene " + s.token + ", which " + store_path + " assigns to it");
    }
    SceneResult r = std::move(it->second);
    r.log_name = s.log_name;
    r.ego_vehicle_id = s.ego_vehicle_id;
    r.map_name = s.map_name;
    r.t0_us = s.t0_us;
    r.command = s.driving_command;
    merged.scenes.push_back(std::move(r));
    ++taken[shard_of[i]];
  }
  for (std::size_t k = 0; k < parts.size(); ++k) {
    if (taken[k] != results[k].scenes.size()) {
      throw InputError(parts[k].dir + ": holds scenes that are not shard " +
                       shard_name(parts[k].shard) + " of " + store_path);
    }
    merged.resumed += results[k].resumed;
    // The parts ran side by side: the merged run took as long as its slowest part.
    merged.wall_seconds = std::max(merged.wall_seconds, results[k].wall_s);
  }

  fs::create_directories(out);
  ordered_json manifest = first.identity;
  ordered_json run = first.manifest.value("run", ordered_json::object());
  ordered_json merged_from = ordered_json::array();
  for (const Part& p : parts) merged_from.push_back(p.dir);
  run["merged_from"] = std::move(merged_from);
  manifest["run"] = std::move(run);
  sim::write_file_atomically((out / "manifest.json").string(), manifest.dump(2) + "\n");

  // The parts' journals (one line per scene), so the merged folder resumes like any run.
  std::string journal, log;
  for (const Part& p : parts) {
    journal += read_bytes(fs::path(p.dir) / "journal.jsonl");
    log += read_bytes(fs::path(p.dir) / "run.log");
    copy_aux(p, out);
  }
  sim::write_file_atomically((out / "journal.jsonl").string(), journal);
  log += "merged " + std::to_string(parts.size()) + " parts (" + std::to_string(scenes.size()) +
         " scenes) into " + out.string() + "\n";
  sim::write_file_atomically((out / "run.log").string(), log);

  const std::string label = split.value("label", std::string());
  const ordered_json& policy_json = first.identity.value("policy", ordered_json::object());
  const auto mode = scoring::parse_scoring_mode(
      first.identity.value("scorer", ordered_json::object()).value("mode", std::string()));
  if (!mode) throw InputError(first_manifest + ".scorer.mode: unknown scorer");
  write_run_results(out.string(), label, policy_json.value("name", std::string()), *mode,
                    results.front().jobs, merged);
  return merged;
}

}  // namespace s2sim::eval
