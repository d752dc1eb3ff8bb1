// `s2sim scenes export-case SPLIT TOKEN`: a stored scene's metric cache, prepared as NAVSIM
// prepares it, written as a self-contained `s2sim-scoring-case/1` file (docs/formats.md), with a
// submission (default: the human trajectory). Anyone can then score the scene with NAVSIM's own
// Python next to `s2sim score --case`.

#include <memory>
#include <string>

#include <s2sim/scenarios/scene_store.h>
#include <s2sim/scenarios/split_store.h>
#include <s2sim/scoring/scene_maps.h>
#include <s2sim/scoring/scene_preparation.h>
#include <s2sim/scoring/score_columns.h>
#include <s2sim/scoring/scoring_case.h>
#include <s2sim/scoring/trajectory_file.h>
#include <s2sim/sim/atomic_file.h>
#include <s2sim/sim/input_error.h>

#include "commands.h"
#include "standard_output.h"

namespace s2sim::app {
namespace {

struct ExportCaseOptions {
  std::string split;
  std::string token;
  std::string data_dir;
  std::string trajectory;
  std::string scorer = "navsim-v1";
  std::string output;
};

void export_case(const ExportCaseOptions& o) {
  const scoring::ScoringMode mode = scoring::scoring_mode_option(o.scorer);
  const std::string store_path = scenarios::split_store_path(o.split, o.data_dir);
  sim::refuse_output_over_input("--output", o.output, "split store", store_path);
  sim::refuse_output_over_input("--output", o.output, "--trajectory", o.trajectory);
  const scenarios::SceneStore store = scenarios::SceneStore::open(store_path);
  const scenarios::Scene scene = store.load(o.token);
  scoring::SceneMaps maps;
  const scoring::ScorerVersion version = scoring::scorer_version(mode);
  const scoring::PreparedScene prepared =
      scoring::prepare_scene(scene, maps.get(scene.map_name), version);
  const scoring::RelativeTrajectory trajectory = o.trajectory.empty()
                                                     ? prepared.context.human_trajectory
                                                     : scoring::read_trajectory_file(o.trajectory);
  const std::string text = scoring::scoring_case_json(prepared.context, trajectory,
                                                      scene.log_name + "/" + scene.token, version)
                               .dump(1) +
                           "\n";
  if (o.output.empty()) {
    write_standard_output(text);
  } else {
    sim::write_file_atomically(o.output, text);
  }
}

}  // namespace

void add_export_case_command(CLI::App& scenes) {
  auto o = std::make_shared<ExportCaseOptions>();
  CLI::App* cmd = scenes.add_subcommand(
      "export-case", "Write a scene's prepared metric cache as an s2sim-scoring-case/1 file");
  cmd->add_option("split", o->split, "Split name, .yaml definition or .sqlite store")->required();
  cmd->add_option("token", o->token, "Scene token")->required();
  cmd->add_option("--data", o->data_dir,
                  "Directory of the scene stores (default: scenarios/data in the source tree)");
  cmd->add_option("--trajectory", o->trajectory,
                  "The submission to include (trajectory JSON; default: the human trajectory)");
  cmd->add_option("--scorer", o->scorer,
                  "The scorer whose metric cache to prepare: navsim-v1 (default), navsim-v2 or "
                  "navsim-v2-scorer-only (the same cache as navsim-v2)");
  cmd->add_option("--output,-o", o->output, "Output file (default: standard output)");
  cmd->callback([o] { export_case(*o); });
}

}  // namespace s2sim::app
