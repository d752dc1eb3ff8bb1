// `s2sim merge PARTS... --out RUN`: the part folders of a sharded run (`eval --shard I/N`) into
// one run folder, byte-identical to the unsharded run's (docs/user_guide.md, "Sharded, MPI and
// Slurm runs").

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <s2sim/eval/run_merge.h>

#include "commands.h"

namespace s2sim::app {

void add_merge_command(CLI::App& app) {
  struct MergeArgs {
    std::vector<std::string> parts;
    std::string out;
  };
  auto a = std::make_shared<MergeArgs>();
  auto* cmd = app.add_subcommand(
      "merge", "Merge the part folders of a sharded run (eval --shard I/N) into one run folder");
  cmd->add_option("parts", a->parts, "Part folders, one per shard, in any order")->required();
  cmd->add_option("--out,-o", a->out, "The merged run folder")->required();
  cmd->callback([a] {
    const eval::EvaluationResult r = eval::merge_run_parts(a->parts, a->out);
    std::cout << r.table << "merged " << a->parts.size() << " parts into run folder: " << a->out
              << "\n";
  });
}

}  // namespace s2sim::app
