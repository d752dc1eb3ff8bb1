#include <cstdio>
#include <exception>
#include <string>

#include <CLI/CLI.hpp>

#include <s2sim/sim/input_error.h>
#include <s2sim/sim/version.h>

#include "commands.h"

int main(int argc, char** argv) {
  CLI::App app{"s2sim: closed-loop, NAVSIM-style evaluation of end-to-end driving policies"};
  app.set_version_flag("--version",
                       std::string("s2sim ") + s2sim::kVersion + " (" + s2sim::kGitRevision + ")");
  app.require_subcommand(1);
  s2sim::app::add_simulate_command(app);
  s2sim::app::add_score_command(app);
  s2sim::app::add_map_command(app);
  s2sim::app::add_scenes_command(app);
  s2sim::app::add_eval_command(app);
  s2sim::app::add_render_command(app);
  s2sim::app::add_compare_command(app);
  s2sim::app::add_replay_command(app);
  s2sim::app::add_report_command(app);
  s2sim::app::add_policy_host_command(app);
  s2sim::app::add_merge_command(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // Usage errors are bad input too: exit code 2, as for malformed files.
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const s2sim::app::CommandOutcome& outcome) {
    return outcome.exit_code;
  } catch (const s2sim::InputError& e) {
    std::fprintf(stderr, "s2sim: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    // Not the input's fault (an unwritable output path, a bug): exit code 1.
    std::fprintf(stderr, "s2sim: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
