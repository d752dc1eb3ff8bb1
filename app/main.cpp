#include <cstdio>
#include <exception>
#include <string>

#include <CLI/CLI.hpp>

#include <s2sim/sim/input_error.h>
#include <s2sim/sim/version.h>

#include "commands.h"
#include "standard_output.h"

namespace {

// CLI11 answers `s2sim bogus` with "The following argument was not expected: bogus"; say what
// is wrong instead. Walks the leading words through the subcommands that require one, and stops
// at the first option (its value could look like a word).
bool refuse_unknown_subcommand(CLI::App& app, int argc, char** argv) {
  CLI::App* current = &app;
  std::string words = "s2sim";
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word.empty() || word.front() == '-' || current->get_require_subcommand_min() == 0) break;
    CLI::App* next = nullptr;
    for (CLI::App* sub : current->get_subcommands([](const CLI::App*) { return true; })) {
      if (sub->check_name(word)) next = sub;
    }
    if (next == nullptr) {
      std::fprintf(stderr, "s2sim: unknown subcommand '%s' (see %s --help)\n", word.c_str(),
                   words.c_str());
      return true;
    }
    current = next;
    words += " " + word;
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  s2sim::app::buffer_standard_output();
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
  s2sim::app::add_dataset_command(app);

  if (refuse_unknown_subcommand(app, argc, argv)) return 2;
  try {
    try {
      app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
      // Usage errors are bad input too: exit code 2, as for malformed files.
      const int code = app.exit(e);
      if (code != 0) return 2;
    } catch (const s2sim::app::CommandOutcome& outcome) {
      s2sim::app::finish_standard_output();
      return outcome.exit_code;
    }
    // A result that did not reach standard output (a full disk, a closed pipe) is a failure.
    s2sim::app::finish_standard_output();
  } catch (const s2sim::app::StandardOutputError& e) {
    std::fprintf(stderr, "s2sim: %s\n", e.what());
    return 1;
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
