#pragma once
// The closed-loop mode of `s2sim eval` (docs/closed_loop.md): every scene is one re-planning
// episode from its t0, scored with nuPlan's closed-loop score and closed-loop PDMS.

#include <string>

#include <s2sim/closed_loop/background_agents.h>
#include <s2sim/eval/fill_run_folder.h>
#include <s2sim/eval/open_loop.h>

namespace s2sim::eval {

struct ClosedLoopOptions {
  // The policy, split, run folder and their options, as for the open-loop mode (`mode` unused).
  EvaluationOptions run = {};
  closed_loop::AgentsMode agents = closed_loop::AgentsMode::kLog;
  double horizon_s = 15.0;  // cut to each episode's log
  double replan_period_s = 0.5;
  // The episode store; "" = the scenes' own 5 s logs.
  std::string episodes_path = {};
  // Where PDM-Closed's reference episodes are kept and reused
  // (closed_loop/reference_episode_cache.h);
  // "" = driven for every run.
  std::string reference_cache_dir = {};
};

// The episode store `s2sim eval` uses by default: `<store>.episodes.sqlite` beside the scene
// store when it exists, else "" (the scenes' own logs).
std::string default_episode_store(const std::string& scene_store_path);

// Runs every selected scene as an episode into the run folder: scores.csv (one row per episode,
// docs/metrics.md "Closed loop"), summary.json, manifest.json, and episodes/<token>.json (the
// episode's trajectory, agents, plans and infractions; docs/formats.md "Episode files").
RunFolderResult run_closed_loop(const ClosedLoopOptions& options);

}  // namespace s2sim::eval
