// `s2sim eval` (a policy on a split, into a run folder) and `s2sim rescore` (a finished run's
// trajectories with another scorer). Run folders: docs/user_guide.md.

#include <chrono>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <s2sim/eval/closed_loop_eval.h>
#include <s2sim/eval/open_loop.h>
#include <s2sim/policy/plan_validation.h>
#include <s2sim/scenarios/split_store.h>
#include <s2sim/scoring/score_columns.h>
#include <s2sim/sim/input_error.h>

#include "commands.h"
#include "mpi_eval.h"
#include "option_checks.h"

namespace s2sim::app {
namespace {

// Beyond these, a value is a typo rather than a wish (a week of plan time, 4096 threads).
constexpr std::int64_t kMaxJobs = 4096;
constexpr double kMaxTimeoutS = 7 * 86400.0;

struct EvalArgs {
  std::string split;
  std::string data_dir;
  std::string policy;
  std::vector<std::string> policy_config;
  std::string scorer = "navsim-v1";
  int jobs = 0;
  std::string out;
  bool out_given = false;  // `--out ''` is refused, not taken as "the default folder"
  bool resume = false;
  std::string scenes;
  std::size_t limit = 0;
  double plan_timeout_s = 60.0;
  std::string sampling = "8x0.5";
  std::uint64_t seed = 0;
  std::string progress = "auto";
  std::string rig = "nuplan";
  bool distortion = false;
  std::string policy_server;
  bool isolate = false;
  int policy_restarts = 3;
  double batch_wait_ms = 2.0;
  double server_start_timeout_s = 120.0;
  bool allow_remote = false;
  std::string shard;  // "I/N"
  bool mpi = false;
  std::string mode = "open-loop";
  std::string agents = "log";
  double horizon_s = 15.0;
  double replan_period_s = 0.5;
  std::string episodes;
  std::string reference_cache;
  bool closed_loop_option = false;  // one of the four above was given
};

std::vector<std::string> split_tokens(const std::string& list) {
  std::vector<std::string> tokens;
  std::stringstream in(list);
  for (std::string t; std::getline(in, t, ',');) {
    if (!t.empty()) tokens.push_back(t);
  }
  return tokens;
}

std::string default_run_dir(const EvalArgs& a) {
  const std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof(stamp), "%Y%m%d-%H%M%S", std::localtime(&now));
  std::string policy = a.policy.rfind("remote", 0) == 0 ? std::string("remote") : a.policy;
  if (const auto slash = policy.find_last_of('/'); slash != std::string::npos) {
    policy = policy.substr(slash + 1);
  }
  std::string split = a.split;
  if (const auto slash = split.find_last_of('/'); slash != std::string::npos) {
    split = split.substr(slash + 1);
  }
  // Shards started in the same second must not share a folder.
  std::string shard = a.shard;
  if (const auto slash = shard.find('/'); slash != std::string::npos) {
    shard = "-shard" + shard.substr(0, slash) + "of" + shard.substr(slash + 1);
  }
  return "results/" + std::string(stamp) + "-" + split + "-" + policy + "-" + a.scorer + shard;
}

void run_eval(const EvalArgs& a) {
  eval::EvaluationOptions o;
  o.store_path = scenarios::split_store_path(a.split, a.data_dir);
  if (const std::string w = scenarios::outdated_store_warning(a.split, o.store_path); !w.empty()) {
    std::fprintf(stderr, "s2sim: %s\n", w.c_str());
  }
  o.split_label = a.split;
  o.policy = a.policy;
  o.policy_config = a.policy_config;
  o.mode = scoring::scoring_mode_option(a.scorer);
  o.jobs = a.jobs;
  if (a.resume && a.out.empty()) throw InputError("--resume needs --out RUN_FOLDER");
  o.run_dir = a.out.empty() && !a.out_given ? default_run_dir(a) : a.out;
  o.resume = a.resume;
  o.tokens = split_tokens(a.scenes);
  o.limit = a.limit;
  o.plan_timeout_s = a.plan_timeout_s;
  o.sampling = policy::trajectory_sampling_option(a.sampling, a.policy);
  o.seed = a.seed;
  o.progress = eval::progress_display_option(a.progress);
  o.rig = a.rig;
  o.distortion = a.distortion;
  o.policy_server = a.policy_server;
  o.isolate = a.isolate;
  o.policy_restarts = a.policy_restarts;
  o.batch_wait_ms = a.batch_wait_ms;
  o.server_start_timeout_s = a.server_start_timeout_s;
  o.allow_non_loopback = a.allow_remote;
  if (!a.shard.empty()) o.shard = eval::parse_shard(a.shard);
  if (a.mpi) {
    if (a.mode == "closed-loop") throw InputError("--mpi runs --mode open-loop only (use --shard)");
    if (!a.shard.empty()) {
      throw InputError(
          "--mpi and --shard exclude each other (under --mpi, rank r of N is shard r/N)");
    }
    if (a.out.empty()) throw InputError("--mpi needs --out RUN_FOLDER (all ranks write into it)");
    run_mpi_eval(o);
    return;
  }
  if (a.mode == "closed-loop") {
    if (a.scorer != "navsim-v1") {
      throw InputError("--scorer does not apply to --mode closed-loop (it has its own scores)");
    }
    eval::ClosedLoopOptions c;
    c.agents = closed_loop::parse_agents_mode(a.agents);
    c.horizon_s = a.horizon_s;
    c.replan_period_s = a.replan_period_s;
    c.episodes_path = a.episodes.empty() ? eval::default_episode_store(o.store_path) : a.episodes;
    c.reference_cache_dir = a.reference_cache;
    c.run = std::move(o);
    const eval::RunFolderResult r = eval::run_closed_loop(c);
    std::cout << r.table << "run folder: " << c.run.run_dir << "\n";
    const std::size_t invalid = r.summary["invalid"].get<std::size_t>();
    if (invalid > 0) {
      std::cout << invalid << " invalid episodes (reasons in " << c.run.run_dir
                << "/summary.json)\n";
    }
    return;
  }
  if (a.mode != "open-loop") {
    throw InputError("--mode: '" + a.mode + "' is not a mode (open-loop, closed-loop)");
  }
  if (a.closed_loop_option) {
    throw InputError(
        "--agents, --horizon, --replan, --episodes and --reference-cache need --mode closed-loop");
  }
  const eval::EvaluationResult r = eval::run_evaluation(o);
  std::cout << r.table << "run folder: " << o.run_dir << "\n";
  const std::size_t invalid = r.summary["invalid"].get<std::size_t>();
  if (invalid > 0) {
    std::cout << invalid << " invalid scenes (reasons in " << o.run_dir << "/summary.json)\n";
  }
}

}  // namespace

void add_eval_command(CLI::App& app) {
  auto a = std::make_shared<EvalArgs>();
  auto* cmd = app.add_subcommand("eval", "Evaluate a policy on a split into a run folder");
  cmd->add_option("--split", a->split, "Split name, .yaml definition or .sqlite store")->required();
  cmd->add_option("--data", a->data_dir, "Directory of the scene stores (default: scenarios/data)");
  cmd->add_option("--policy", a->policy,
                  "Built-in policy name, the path of a plugin (.so), or remote:unix:PATH / "
                  "remote:tcp:127.0.0.1:PORT (a policy server; docs/protocol.md)")
      ->required();
  cmd->add_option("--policy-config", a->policy_config, "Policy option key=value (repeatable)")
      ->check(printable_text());
  cmd->add_option("--scorer", a->scorer, "navsim-v1 (default), navsim-v2, navsim-v2-scorer-only");
  cmd->add_option("--jobs,-j", a->jobs, "Threads (default 0: one per core)")
      ->check(whole_in(0, kMaxJobs));
  cmd->add_option("--out,-o", a->out,
                  "Run folder (default: results/<time>-<split>-<policy>-<scorer>)")
      ->each([a](const std::string&) { a->out_given = true; });
  cmd->add_flag("--resume", a->resume, "Continue an interrupted run in --out");
  cmd->add_option("--scenes", a->scenes, "Only these scene tokens (comma-separated)");
  cmd->add_option("--limit", a->limit, "Only the first N scenes of the split (N >= 1)")
      ->check(whole_in(1, INT64_MAX));
  cmd->add_option("--plan-timeout", a->plan_timeout_s,
                  "Seconds a plan may take before its scene is invalid (0: no limit)")
      ->check(finite_in(0.0, kMaxTimeoutS));
  cmd->add_option("--trajectory-sampling", a->sampling,
                  "Expected plan sampling POSESxINTERVAL (default 8x0.5, NAVSIM's)");
  cmd->add_option("--seed", a->seed, "Seed recorded in the manifest")->check(unsigned_64());
  cmd->add_option("--progress", a->progress, "auto (bar on a terminal), bar, lines, none");
  cmd->add_option("--rig", a->rig,
                  "Camera rig for policies that ask for cameras: a bundled rig (nuplan, "
                  "wide_front) or a rig YAML file (default nuplan)");
  cmd->add_flag("--distortion", a->distortion,
                "Render camera images with the rig's lens distortion (default: undistorted)");
  cmd->add_option("--policy-server", a->policy_server,
                  "Command that starts the policy server (with --policy remote[:ADDRESS]); s2sim "
                  "supervises it and restarts it after a crash or hang");
  cmd->add_flag("--isolate", a->isolate,
                "Run the built-in or plugin policy in a child process, so a crash costs only "
                "the scenes in flight");
  cmd->add_option("--policy-restarts", a->policy_restarts,
                  "Restarts (or reconnects) of a failing policy server per run (default 3)")
      ->check(CLI::Range(0, 1000));
  cmd->add_option("--batch-wait-ms", a->batch_wait_ms,
                  "How long a batch for a remote policy may wait to fill (default 2)")
      ->check(finite_in(0.0, 10000.0));
  cmd->add_option("--policy-server-start-timeout", a->server_start_timeout_s,
                  "Seconds a started server may take to listen (default 120)")
      ->check(finite_in(0.1, 86400.0));
  cmd->add_flag("--allow-remote", a->allow_remote,
                "Allow a policy server address off the loopback interface (no authentication)");
  cmd->add_option("--shard", a->shard,
                  "Evaluate only shard I of N (0 <= I < N) into --out, a part for s2sim merge");
  cmd->add_flag("--mpi", a->mpi,
                std::string("Under mpirun: rank r evaluates shard r/N into OUT/parts/r, rank 0 "
                            "merges into --out") +
                    (mpi_available() ? "" : " (not in this build: no MPI)"));
  cmd->add_option("--mode", a->mode,
                  "open-loop (default: one plan per scene, NAVSIM) or closed-loop (re-planning "
                  "episodes; docs/closed_loop.md)");
  const auto closed_loop_given = [a](const std::string&) { a->closed_loop_option = true; };
  cmd->add_option("--agents", a->agents,
                  "Closed loop: background agents, log (default), idm or sumo")
      ->each(closed_loop_given);
  cmd->add_option("--horizon", a->horizon_s,
                  "Closed loop: episode length in seconds, cut to the log (default 15)")
      ->check(finite_in(0.1, 3600.0))
      ->each(closed_loop_given);
  cmd->add_option("--replan", a->replan_period_s,
                  "Closed loop: seconds between plans, a multiple of 0.1 up to 4 (default 0.5)")
      ->check(finite_in(0.1, 4.0))
      ->each(closed_loop_given);
  cmd->add_option("--episodes", a->episodes,
                  "Closed loop: the episode store (default: <store>.episodes.sqlite beside the "
                  "scene store if it exists, else the scenes' own 5 s logs)")
      ->each(closed_loop_given);
  cmd->add_option("--reference-cache", a->reference_cache,
                  "Closed loop: keep PDM-Closed's reference episodes of the split in DIR and reuse "
                  "them (same scores, a third of the time)")
      ->each(closed_loop_given);
  cmd->callback([a] { run_eval(*a); });

  auto r = std::make_shared<
      std::tuple<std::string, std::string, std::string, int, std::string, std::string>>(
      "", "navsim-v1", "", 0, "auto", "");
  auto* rescore =
      app.add_subcommand("rescore", "Score a finished run's trajectories with another scorer");
  rescore->add_option("run", std::get<0>(*r), "Run folder")->required();
  rescore->add_option("--scorer", std::get<1>(*r), "navsim-v1, navsim-v2, navsim-v2-scorer-only")
      ->required();
  rescore->add_option("--out,-o", std::get<2>(*r),
                      "Where to write (default: RUN/rescore-<scorer>)");
  rescore->add_option("--jobs,-j", std::get<3>(*r), "Threads (default 0: one per core)")
      ->check(whole_in(0, kMaxJobs));
  rescore->add_option("--progress", std::get<4>(*r), "auto, bar, lines, none");
  rescore->add_option("--reference-cache", std::get<5>(*r),
                      "Keep PDM-Closed's references of the split in DIR and reuse them "
                      "(same scores, less planning)");
  rescore->callback([r] {
    const auto& [run, scorer, out, jobs, progress, reference_cache] = *r;
    const scoring::ScoringMode mode = scoring::scoring_mode_option(scorer);
    const std::string out_dir = out.empty() ? run + "/rescore-" + scorer : out;
    eval::check_rescore_folders(run, out_dir);
    const eval::EvaluationResult result = eval::rescore_run(
        run, mode, out_dir, jobs, eval::progress_display_option(progress), reference_cache);
    std::cout << result.table << "written to: " << out_dir << "\n";
  });
}

}  // namespace s2sim::app
