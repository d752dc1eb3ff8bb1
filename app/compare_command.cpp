// `s2sim compare`: runs of one split side by side (Table I) with paired differences, bootstrap
// intervals and sign tests against the first run (docs/user_guide.md, "Compare two checkpoints").

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include <s2sim/eval/run_folder.h>
#include <s2sim/replay/run_comparison.h>
#include <s2sim/sim/atomic_file.h>
#include <s2sim/sim/input_error.h>

#include "commands.h"

namespace s2sim::app {
namespace {

struct CompareArgs {
  std::vector<std::string> runs;
  std::vector<std::string> labels;
  std::string format = "markdown";
  std::string out;
  bool consecutive = false;
  std::uint64_t seed = 0;
  int resamples = 10'000;
  std::size_t worst = 10;
};

replay::TableFormat parse_format(const std::string& name) {
  if (name == "markdown") return replay::TableFormat::kMarkdown;
  if (name == "latex") return replay::TableFormat::kLatex;
  if (name == "csv") return replay::TableFormat::kCsv;
  throw InputError("compare: --format: unknown format '" + name + "' (markdown, latex, csv)");
}

void run_compare(const CompareArgs& a) {
  const replay::TableFormat format = parse_format(a.format);
  if (a.resamples < 1) throw InputError("compare: --resamples: must be at least 1");
  std::vector<eval::RunFolder> runs;
  for (const std::string& dir : a.runs) runs.push_back(eval::read_run_folder(dir));
  replay::CompareOptions options;
  options.labels = a.labels;
  options.consecutive = a.consecutive;
  options.bootstrap.seed = a.seed;
  options.bootstrap.resamples = a.resamples;
  options.worst = a.worst;
  replay::check_comparable(runs, options);
  std::string note;
  const replay::SceneGroups groups = replay::read_scene_groups(runs.front(), &note);
  replay::Comparison comparison = replay::compare_runs(runs, groups, options);
  comparison.groups_note = note;
  const std::string text = replay::format_comparison(comparison, format);
  if (a.out.empty()) {
    std::cout << text;
  } else {
    sim::write_file_atomically(a.out, text);
  }
}

}  // namespace

void add_compare_command(CLI::App& app) {
  auto a = std::make_shared<CompareArgs>();
  auto* cmd = app.add_subcommand(
      "compare", "Compare runs of one split: a table of means and paired differences");
  cmd->add_option("runs", a->runs, "Run folders; the first is the base")->required();
  cmd->add_option("--labels", a->labels, "One label per run (default: the policies' names)")
      ->delimiter(',');
  cmd->add_option("--format", a->format, "markdown (default), latex, csv");
  cmd->add_option("--out,-o", a->out, "Write the table to this file (default: stdout)");
  cmd->add_flag("--consecutive", a->consecutive,
                "Each run against the one before it (ablations), not against the first");
  cmd->add_option("--seed", a->seed, "Bootstrap seed (default 0)");
  cmd->add_option("--resamples", a->resamples, "Bootstrap resamples (default 10000)");
  cmd->add_option("--worst", a->worst, "How many largest-loss scenes to list (default 10)");
  cmd->callback([a] { run_compare(*a); });
}

}  // namespace s2sim::app
