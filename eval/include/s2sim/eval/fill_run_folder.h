#pragma once
// The run folder every evaluation mode writes (docs/user_guide.md, "Run folders"): manifest.json
// first, then one journal line per finished scene, and at the end scores.csv, trajectories.json,
// summary.json and run.log, each written atomically. With `resume`, scenes in the journal of an
// interrupted run with the same manifest are not recomputed; the final files are byte-identical
// to an uninterrupted run's and independent of `jobs`.

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <s2sim/eval/progress_meter.h>
#include <s2sim/eval/scene_runner.h>
#include <s2sim/eval/shard.h>

namespace s2sim::eval {

// What a run folder holds, whatever the mode.
struct RunFolderOptions {
  std::string store_path;   // the split's .sqlite scene store
  std::string split_label;  // the name the user gave (manifest, tables)
  std::string run_dir;
  bool resume = false;
  std::vector<std::string> tokens = {};  // only these scenes (split order kept); empty = all
  std::size_t limit = 0;                 // only the first N scenes of the split; 0 = all
  // Only this shard of the selection (`--shard I/N`); the folder is then one part for
  // `s2sim merge`. A shard may hold no scenes.
  Shard shard = {};
  int jobs = 0;  // threads; 0 = one per core
  ProgressDisplay progress = ProgressDisplay::kAuto;
};

struct RunFolderResult {
  std::vector<SceneRow> rows;  // split order
  std::size_t resumed = 0;     // scenes taken from an interrupted run's journal
  double wall_seconds = 0.0;
  nlohmann::ordered_json summary;  // what summary.json holds
  std::string table;               // the printed summary table
};

// Runs `runner` on the selected scenes into the run folder. Throws InputError for a bad split,
// selection, set-up or a run folder that does not match; a scene that throws anything else
// ends the run with that scene named (the journal keeps the finished ones).
RunFolderResult fill_run_folder(const RunFolderOptions& options, SceneRunner& runner);

// `jobs`, or one per core when it is 0.
int effective_jobs(int jobs);

}  // namespace s2sim::eval
