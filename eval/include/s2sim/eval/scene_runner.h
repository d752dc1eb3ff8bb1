#pragma once
// What an evaluation mode computes per scene, as the run folder (fill_run_folder.h) asks for it.
// The run folder owns everything a mode shares with the others: scene selection and shards, the
// manifest and the --resume check, the journal, jobs and their order, progress, run.log and the
// tables. A mode says what identifies it in the manifest, what its columns are, and gives one
// row (and a journal entry) per scene: the open-loop mode (open_loop.h) plans once and scores
// the plan; a closed-loop mode runs an episode.

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <s2sim/eval/run_tables.h>
#include <s2sim/scenarios/scene_store.h>

namespace s2sim::eval {

// The run's run.log (timestamped lines, flushed at once). A cheap handle: copies write to the same
// file, also after the run (a remote policy may still report a restart). Thread-safe.
class RunLog {
 public:
  explicit RunLog(const std::string& path);
  void info(const std::string& line) const;
  void warn(const std::string& line) const;
  void error(const std::string& line) const;

 private:
  struct File;
  std::shared_ptr<File> file_;
};

// What the run folder reads back from a journal entry before it trusts it.
struct JournalKey {
  std::string token;
  bool lost = false;  // not final: the scene is computed again
};

// A scene as a mode finished it: its row and the journal entry that restores the row on
// --resume (a JSON object with at least "token" and "valid"; "lost": true when not final).
struct SceneOutcome {
  SceneRow row;
  nlohmann::ordered_json journal_entry;
};

class SceneRunner {
 public:
  virtual ~SceneRunner() = default;

  // Called once the scenes are chosen, before the run folder is touched: set-up that can fail
  // on bad input (the policy, its sensors) throws InputError here, so nothing is written.
  virtual void open(const scenarios::SceneStore& store,
                    const std::vector<scenarios::SceneSummary>& scenes) = 0;

  // The manifest's "scorer" section, and the sections that follow "split" (policy, sampling,
  // ...): everything that changes the numbers, since --resume requires them to be equal.
  virtual nlohmann::ordered_json scorer_manifest() const = 0;
  virtual nlohmann::ordered_json manifest_sections() const = 0;
  // Leaves out of both manifests what may differ between a run and its resumption.
  virtual void comparable_manifests(nlohmann::ordered_json& run,
                                    nlohmann::ordered_json& now) const {
    (void)run;
    (void)now;
  }

  // The tables' layout without the split label (the run folder fills it in).
  virtual RunTableLayout layout() const = 0;

  // Called once run.log is open, before the scenes: loads what the scenes share (maps).
  virtual void start(int jobs, const RunLog& log) = 0;

  // Scene `index` of open()'s scenes. Called from several threads at once, each index once.
  // A scene the input or the policy makes fail is an invalid row; anything else (a bug) is
  // thrown and ends the run.
  virtual SceneOutcome run_scene(std::size_t index) = 0;

  // A journal entry of an interrupted run, checked (InputError naming `where` when it is not one
  // of this mode's), and the row it restores for scene `index`.
  virtual JournalKey check_journal_entry(const nlohmann::json& entry,
                                         const std::string& where) const = 0;
  virtual SceneRow resume_scene(std::size_t index, const nlohmann::json& entry,
                                const std::string& where) = 0;

  // After the last scene: passes over all of them (NAVSIM v2's two-frame comfort pairs
  // consecutive scenes); may change any row.
  virtual void finish(std::vector<SceneRow>& rows, int jobs) {
    (void)rows;
    (void)jobs;
  }
};

}  // namespace s2sim::eval
