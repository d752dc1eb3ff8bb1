#include "s2sim/eval/fill_run_folder.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>
#include <thread>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <s2sim/eval/progress_meter.h>
#include <s2sim/scenarios/scene_store.h>
#include <s2sim/sim/atomic_file.h>
#include <s2sim/sim/input_error.h>
#include <s2sim/sim/json_input.h>
#include <s2sim/sim/version.h>

#include "run_folder_safety.h"
#include "run_journal.h"
#include "unexpected_exit_guard.h"

namespace s2sim::eval {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

constexpr const char* kRunFormat = "s2sim-run/1";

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

// The scenes to evaluate, in split order.
std::vector<scenarios::SceneSummary> select_scenes(const scenarios::SceneStore& store,
                                                   const RunFolderOptions& o) {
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

// The identity of a run: everything in manifest.json but "run" (which says how it ran), and what
// a resumed run must agree on. The mode's sections keep the order runs have always had: the
// scorer before the split, the policy and the rest after it, a part's shard last.
ordered_json manifest_identity(const RunFolderOptions& o, const scenarios::SceneStore& store,
                               const std::vector<scenarios::SceneSummary>& selected,
                               const SceneRunner& runner) {
  ordered_json m;
  m["format"] = kRunFormat;
  m["s2sim"] = {{"version", kVersion}, {"git_revision", kGitRevision}};
  m["scorer"] = runner.scorer_manifest();
  ordered_json selection;
  selection["tokens"] = o.tokens.empty() ? ordered_json(nullptr) : ordered_json(o.tokens);
  selection["limit"] = o.limit;
  m["split"] = {{"label", o.split_label},
                {"name", store.metadata().split_name},
                {"store", fs::absolute(store.path()).lexically_normal().string()},
                {"hash", store.metadata().split_hash},
                {"scenes", selected.size()},
                {"selection", selection}};
  const ordered_json sections = runner.manifest_sections();
  for (const auto& [key, value] : sections.items()) m[key] = value;
  // Only parts of a sharded run have this, and it is all that differs between them (`s2sim
  // merge` checks the rest and leaves it out of the merged manifest).
  if (o.shard.count > 0) {
    m["shard"] = {{"index", o.shard.index},
                  {"count", o.shard.count},
                  {"scenes", scenes_of_shard(selected, o.shard).size()}};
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

// A new run folder, or the interrupted run to resume when its manifest matches; writes the
// manifest.
void open_run_folder(const RunFolderOptions& o, const SceneRunner& runner,
                     const ordered_json& identity, int jobs) {
  const fs::path manifest_path = fs::path(o.run_dir) / "manifest.json";
  if (fs::exists(manifest_path)) {
    if (!o.resume) {
      throw InputError(o.run_dir +
                       ": already holds a run; pass --resume to continue it or "
                       "choose another --out");
    }
    ordered_json previous =
        ordered_json::parse(json_input::parse_file(manifest_path.string()).dump());
    previous.erase("run");
    ordered_json now = identity;
    runner.comparable_manifests(previous, now);
    const std::string diff = first_difference(previous, now, "");
    if (!diff.empty()) throw InputError(o.run_dir + ": cannot resume: " + diff);
  }
  ordered_json full_manifest = identity;
  full_manifest["run"] = {
      {"jobs", jobs},
      {"host", {{"cpu", host_cpu()}, {"cores", std::thread::hardware_concurrency()}}}};
  sim::write_file_atomically(manifest_path.string(), full_manifest.dump(2) + "\n");
}

}  // namespace

int effective_jobs(int jobs) {
  if (jobs > 0) return jobs;
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

RunFolderResult fill_run_folder(const RunFolderOptions& o, SceneRunner& runner) {
  const auto wall_start = std::chrono::steady_clock::now();
  check_run_folder(o.run_dir, o.resume);
  // From here on a plugin's exit() (in create or plan) must not end s2sim with its status.
  const UnexpectedExitGuard exit_guard(o.run_dir);
  const scenarios::SceneStore store = scenarios::SceneStore::open(o.store_path);
  store.verify_split_hash();
  const std::vector<scenarios::SceneSummary> selected = select_scenes(store, o);
  const std::vector<scenarios::SceneSummary> scenes = scenes_of_shard(selected, o.shard);
  runner.open(store, scenes);
  const int jobs = effective_jobs(o.jobs);

  const fs::path dir(o.run_dir);
  const ordered_json identity = manifest_identity(o, store, selected, runner);
  fs::create_directories(dir);
  const RunFolderLock lock(dir.string());  // before the manifest is read: one run per folder
  open_run_folder(o, runner, identity, jobs);

  RunTableLayout layout = runner.layout();
  layout.split_label = o.split_label;
  const RunLog log((dir / "run.log").string());
  log.info("eval " + o.split_label + " with " + layout.policy_name + " (" + layout.scorer_name +
           "), " + std::to_string(scenes.size()) + " scenes, " + std::to_string(jobs) + " jobs" +
           (o.resume ? ", resuming" : ""));

  Journal journal((dir / "journal.jsonl").string());
  const std::map<std::string, JournalEntry> finished = journal.load(runner);
  journal.open_for_append();
  runner.start(jobs, log);

  RunFolderResult result;
  result.rows.resize(scenes.size());
  std::vector<std::size_t> pending;
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    const auto it = finished.find(scenes[i].token);
    if (it == finished.end()) {
      pending.push_back(i);
    } else {
      result.rows[i] = runner.resume_scene(i, it->second.entry, it->second.where);
      ++result.resumed;
    }
  }
  if (result.resumed) {
    log.info(std::to_string(result.resumed) + " scenes taken from the journal");
  }

  ProgressMeter meter("eval " + o.split_label, pending.size(), progress_style(o.progress));
  tbb::task_arena arena(jobs);
  arena.execute([&] {
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, pending.size(), 1),
        [&](const tbb::blocked_range<std::size_t>& range) {
          for (std::size_t k = range.begin(); k != range.end(); ++k) {
            const std::size_t i = pending[k];
            const UnexpectedExitGuard::Scene in_flight(scenes[i].token);
            SceneOutcome outcome;
            try {
              outcome = runner.run_scene(i);
            } catch (const InputError&) {
              throw;  // the mode chose to end the run on this input
            } catch (const std::exception& e) {
              // Not the scene's fault (the mode turns bad input into an invalid row): a bug,
              // which must not pass for a scene's result. The journal keeps the scenes so far.
              const std::string what = "scene " + scenes[i].token +
                                       ": internal error: " + e.what() + " (the run stops; " +
                                       o.run_dir + "/journal.jsonl keeps the finished scenes)";
              log.error(what);
              throw std::runtime_error(what);
            }
            if (!outcome.row.valid) {
              log.warn("scene " + outcome.row.token + " invalid: " + outcome.row.reason);
            }
            journal.append(outcome.journal_entry);
            result.rows[i] = std::move(outcome.row);
            meter.advance();
          }
        },
        tbb::simple_partitioner());
  });
  meter.finish();
  runner.finish(result.rows, jobs);

  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  RunTables tables = write_run_tables(dir.string(), layout, result.rows, result.resumed,
                                      result.wall_seconds, jobs);
  result.summary = std::move(tables.summary);
  result.table = std::move(tables.table);
  char done[64];
  std::snprintf(done, sizeof done, "done in %.1f s\n", result.wall_seconds);
  log.info(done + result.table);
  return result;
}

}  // namespace s2sim::eval
