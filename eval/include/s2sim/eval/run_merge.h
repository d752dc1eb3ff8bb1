#pragma once

#include <string>
#include <vector>

#include <s2sim/eval/open_loop.h>

namespace s2sim::eval {

// Merges the part folders of a sharded run (`s2sim eval --shard I/N`, one per shard) into one
// run folder (`s2sim merge`): manifest.json without the shard, scores.csv, trajectories.json and
// summary.json byte-identical to the unsharded run's (summary.json's "timing" aside), the parts'
// journals and aux/ files, so the merged folder is an ordinary run folder (also for --resume).
// Reads the scene store named in the manifests for the split order.
// Throws InputError naming the part folder for a part of another run (any manifest field but the
// shard and "run" differs), a repeated, missing or foreign shard, an unfinished part, or an
// `out_dir` that holds something other than this run.
EvaluationResult merge_run_parts(const std::vector<std::string>& part_dirs,
                                 const std::string& out_dir);

}  // namespace s2sim::eval
