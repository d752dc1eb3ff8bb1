// `s2sim replay`: videos and key frames of chosen scenes of a run (docs/user_guide.md, "Find and
// watch failures").

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include <s2sim/eval/run_folder.h>
#include <s2sim/replay/replay_selection.h>
#include <s2sim/replay/scene_replay.h>
#include <s2sim/sim/input_error.h>

#include "commands.h"

namespace s2sim::app {
namespace {

struct ReplayArgs {
  std::string run;
  std::string token;
  std::size_t worst = 0;
  std::string where;
  std::string out;
};

std::vector<std::string> chosen_scenes(const ReplayArgs& a, const eval::RunFolder& run) {
  const int ways = (a.token.empty() ? 0 : 1) + (a.worst > 0 ? 1 : 0) + (a.where.empty() ? 0 : 1);
  if (ways != 1) throw InputError("replay: give exactly one of TOKEN, --worst K, --where EXPR");
  if (!a.token.empty()) return {a.token};
  if (a.worst > 0) return replay::select_worst(run, a.worst);
  try {
    return replay::select_where(run, replay::parse_scene_filter(a.where, run));
  } catch (const InputError& e) {
    throw InputError(std::string("replay: ") + e.what());
  }
}

void run_replay(const ReplayArgs& a) {
  const eval::RunFolder run = eval::read_run_folder(a.run);
  const std::vector<std::string> tokens = chosen_scenes(a, run);
  if (tokens.empty()) {
    std::cout << "no scene of " << a.run << " matches\n";
    return;
  }
  const std::string out =
      a.out.empty() ? (std::filesystem::path(a.run) / "replays").string() : a.out;
  const replay::RunReplayer replayer(run);
  for (const std::string& token : tokens) {
    const auto start = std::chrono::steady_clock::now();
    const replay::ReplayFiles files = replay::write_replay(replayer.scene(token), out);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    char took[32];
    std::snprintf(took, sizeof took, "%.2f s", seconds);
    std::cout << token << ": " << files.video << " (" << files.codec << ", " << files.frames
              << " frames, " << took << "); key frames:";
    for (const std::string& png : files.key_frames) {
      std::cout << " " << std::filesystem::path(png).filename().string();
    }
    std::cout << "\n";
  }
}

}  // namespace

void add_replay_command(CLI::App& app) {
  auto a = std::make_shared<ReplayArgs>();
  auto* cmd = app.add_subcommand(
      "replay", "Videos and key frames of a run's scenes: one token, the worst K, or a filter");
  cmd->add_option("run", a->run, "Run folder")->required();
  cmd->add_option("token", a->token, "Scene token");
  cmd->add_option("--worst", a->worst, "The K scenes with the lowest score");
  cmd->add_option("--where", a->where,
                  "Scenes whose scores meet EXPR, e.g. 'no_at_fault_collisions<1 and EP>=0.5'");
  cmd->add_option("--out,-o", a->out, "Output folder (default: RUN/replays)");
  cmd->callback([a] { run_replay(*a); });
}

}  // namespace s2sim::app
