#pragma once

#include <CLI/App.hpp>

namespace s2sim::app {

// Each subcommand registers its options and its callback on the top-level app. Callbacks throw
// s2sim::InputError for bad input; main() turns that into one line on stderr and exit code 2.
void add_simulate_command(CLI::App& app);
// `eval` and `rescore`.
void add_eval_command(CLI::App& app);
void add_map_command(CLI::App& app);
void add_scenes_command(CLI::App& app);
void add_score_command(CLI::App& app);
void add_render_command(CLI::App& app);
// `compare`, `replay` and `report`: what the replay library does with finished runs.
void add_compare_command(CLI::App& app);
void add_replay_command(CLI::App& app);
void add_report_command(CLI::App& app);
// `policy-host`: a built-in or plugin policy served over the remote-policy protocol.
void add_policy_host_command(CLI::App& app);
// `merge`: the parts of a sharded run into one run folder.
void add_merge_command(CLI::App& app);
// `dataset export`: training samples of a split.
void add_dataset_command(CLI::App& app);
// `scenes export-case`, registered on the `scenes` subcommand.
void add_export_case_command(CLI::App& scenes);

// Thrown by a command that ran to completion but whose outcome is a failure the caller should
// see in the exit code (e.g. scoring cases that differ from their expected values); main()
// returns `exit_code` and prints nothing more.
struct CommandOutcome {
  int exit_code = 1;
};

}  // namespace s2sim::app
