// `s2sim report`: a static, offline HTML page of a run, optionally compared with other runs
// (docs/user_guide.md, "Find and watch failures").

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include <s2sim/eval/run_folder.h>
#include <s2sim/replay/report.h>

#include "commands.h"

namespace s2sim::app {
namespace {

struct ReportArgs {
  std::string run;
  std::vector<std::string> compare;
  std::vector<std::string> labels;
  std::string out;
  std::size_t gallery = 6;
  std::uint64_t seed = 0;
  int resamples = 10'000;
};

void run_report(const ReportArgs& a) {
  const eval::RunFolder run = eval::read_run_folder(a.run);
  std::vector<eval::RunFolder> others;
  for (const std::string& dir : a.compare) others.push_back(eval::read_run_folder(dir));
  replay::ReportOptions options;
  options.out_dir = a.out;
  options.gallery = a.gallery;
  options.compare.labels = a.labels;
  options.compare.bootstrap.seed = a.seed;
  options.compare.bootstrap.resamples = a.resamples;
  if (!others.empty()) {
    std::vector<eval::RunFolder> all = {run};
    all.insert(all.end(), others.begin(), others.end());
    replay::check_comparable(all, options.compare);
  }
  const replay::ReportFiles files = replay::write_report(run, others, options);
  std::cout << files.index << ": " << files.scene_rows << " scenes, " << files.gallery
            << " replays in the gallery\n";
}

}  // namespace

void add_report_command(CLI::App& app) {
  auto a = std::make_shared<ReportArgs>();
  auto* cmd = app.add_subcommand("report", "A static HTML report of a run (offline, no CDN)");
  cmd->add_option("run", a->run, "Run folder")->required();
  cmd->add_option("--compare", a->compare, "Runs of the same split to compare with (repeatable)");
  cmd->add_option("--labels", a->labels, "One label per run, RUN first")->delimiter(',');
  cmd->add_option("--out,-o", a->out, "Output folder")->required();
  cmd->add_option("--gallery", a->gallery, "Replays of the K worst scenes (default 6; 0: none)");
  cmd->add_option("--seed", a->seed, "Bootstrap seed of the comparison (default 0)");
  cmd->add_option("--resamples", a->resamples, "Bootstrap resamples (default 10000)");
  cmd->callback([a] { run_report(*a); });
}

}  // namespace s2sim::app
