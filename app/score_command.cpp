// `s2sim score`: NAVSIM's PDM score (v1.1 PDMS, v2.2 EPDMS) of a submitted trajectory against a
// self-contained scoring case (`s2sim-scoring-case/1`, docs/formats.md), of every case in a
// folder (checked against the values the cases carry), or against a stored scene of a split
// (its metric cache prepared on the fly, docs/metrics.md "Scene preparation").

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include <s2sim/scenarios/scene_store.h>
#include <s2sim/scenarios/split_store.h>
#include <s2sim/scoring/explanation.h>
#include <s2sim/scoring/scene_maps.h>
#include <s2sim/scoring/scene_preparation.h>
#include <s2sim/scoring/scene_scorer.h>
#include <s2sim/scoring/score_columns.h>
#include <s2sim/scoring/scoring_case.h>
#include <s2sim/scoring/trajectory_file.h>
#include <s2sim/sim/atomic_file.h>
#include <s2sim/sim/input_error.h>

#include "commands.h"
#include "standard_output.h"

namespace s2sim::app {
namespace {

using nlohmann::json;
using scoring::ScorerVersion;
using scoring::SubScores;

using Mode = scoring::ScoringMode;

// The mode's name, scorer version and NAVSIM column names, in its order.
struct ModeInfo {
  std::string_view name;
  ScorerVersion version;
  std::span<const std::string_view> keys;
};

ScorerVersion scorer_version_of(Mode mode) {
  return scoring::scorer_version(mode);
}

ModeInfo mode_info(Mode mode) {
  return {scoring::scoring_mode_name(mode), scoring::scorer_version(mode),
          scoring::score_columns(mode)};
}

double value_of(const SubScores& s, std::string_view key) {
  if (const auto v = scoring::score_column_value(s, key)) return *v;
  throw InputError("expected: unknown metric '" + std::string(key) + "'");
}

nlohmann::ordered_json number_or_null(double v) {
  return std::isnan(v) ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(v);
}

struct CaseResult {
  nlohmann::ordered_json output;   // the reported metrics (+ "explain")
  std::vector<std::string> diffs;  // where they differ from the case's expected values
  bool has_expected = false;
};

// Scores one submission. The keys are the `expected` block's for this mode when there is one
// (then differences are reported), otherwise the mode's NAVSIM columns.
CaseResult score_with(const scoring::SceneScorer& scorer, const scoring::RelativeTrajectory& t,
                      Mode mode, bool explain, const json& expected_blocks,
                      const std::string& source) {
  const ModeInfo info = mode_info(mode);
  const scoring::SceneScorer::Result result = scorer.score(t, explain);
  const SubScores& scores = mode == Mode::kNavsimV2ScorerOnly ? result.scorer : result.final;

  CaseResult r;
  std::vector<std::string> keys(info.keys.begin(), info.keys.end());
  const json* expected = nullptr;
  if (expected_blocks.is_object() && expected_blocks.contains(info.name)) {
    expected = &expected_blocks[std::string(info.name)];
    if (!expected->is_object()) {
      throw InputError(source + ": expected." + std::string(info.name) + ": expected an object");
    }
    // The expected block's keys, in NAVSIM's column order (JSON objects here are not ordered).
    keys.erase(std::remove_if(keys.begin(), keys.end(),
                              [&](const std::string& k) { return !expected->contains(k); }),
               keys.end());
    for (const auto& [key, value] : expected->items()) {
      if (std::find(keys.begin(), keys.end(), key) == keys.end()) keys.push_back(key);
    }
    r.has_expected = true;
  }
  r.output = nlohmann::ordered_json::object();
  for (const std::string& key : keys) {
    double got = 0.0;
    try {
      got = value_of(scores, key);
    } catch (const InputError& e) {
      throw InputError(source + ": " + e.what());
    }
    r.output[key] = number_or_null(got);
    if (!expected) continue;
    const json& want = (*expected)[key];
    if (want.is_null()) {
      if (!std::isnan(got)) r.diffs.push_back(key + " " + json(got).dump() + " (expected null)");
      continue;
    }
    if (!want.is_number()) {
      throw InputError(source + ": expected." + std::string(info.name) + "." + key +
                       ": expected a number or null");
    }
    const double w = want.get<double>();
    const bool continuous = key == "ego_progress" || key == "score";
    const bool same = continuous ? std::abs(got - w) <= 1e-9 : got == w;
    if (!same) r.diffs.push_back(key + " " + json(got).dump() + " (expected " + want.dump() + ")");
  }
  if (explain) {
    nlohmann::ordered_json reasons = nlohmann::ordered_json::object();
    for (const auto& [metric, reason] : scoring::explain(scorer, result)) reasons[metric] = reason;
    r.output["explain"] = reasons;
  }
  return r;
}

// A case exported for one scorer version holds that version's metric cache only.
void check_prepared_for(const scoring::ScoringCase& sc, Mode mode) {
  if (!sc.prepared_for || *sc.prepared_for == scoring::scorer_version(mode)) return;
  const bool v2 = *sc.prepared_for == ScorerVersion::kNavsimV2;
  throw InputError(sc.file + ": prepared for " + (v2 ? "navsim-v2" : "navsim-v1") +
                   " (its objects, red lights and PDM-Closed plan are that version's); score it "
                   "with --scorer " +
                   (v2 ? "navsim-v2 or navsim-v2-scorer-only" : "navsim-v1") +
                   ", or export it again with --scorer " +
                   std::string(scoring::scoring_mode_name(mode)));
}

CaseResult score_case(const scoring::ScoringCase& sc, Mode mode, bool explain,
                      const scoring::RelativeTrajectory* trajectory = nullptr) {
  check_prepared_for(sc, mode);
  const scoring::SceneScorer scorer(sc.context, scorer_version_of(mode));
  return score_with(scorer, trajectory ? *trajectory : sc.trajectory, mode, explain,
                    trajectory ? json() : sc.expected, sc.file);
}

std::vector<std::string> case_files_in(const std::filesystem::path& dir) {
  std::vector<std::string> files;
  std::error_code ec;
  for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->is_regular_file(ec) && it->path().extension() == ".json") {
      files.push_back(it->path().string());
    }
  }
  if (ec) throw InputError(dir.string() + ": cannot read the folder (" + ec.message() + ")");
  std::sort(files.begin(), files.end());
  if (files.empty()) throw InputError(dir.string() + ": no .json scoring cases in this folder");
  return files;
}

// Scores every case of a folder: one line per case and a summary. A case that cannot be read or
// scored (bad input) is reported as invalid with its reason and the others are still scored.
// Returns the exit code: 2 when any case was invalid, else 1 when any counted case differs.
int score_folder(const std::filesystem::path& dir, Mode mode, std::ostream& out) {
  int passed = 0, failed = 0, invalid = 0, skipped = 0;
  for (const std::string& file : case_files_in(dir)) {
    const std::string name = std::filesystem::path(file).stem().string();
    scoring::ScoringCase sc;
    CaseResult r;
    try {
      sc = scoring::read_scoring_case(file);
      r = score_case(sc, mode, false);
    } catch (const InputError& e) {
      ++invalid;
      out << name << "  INVALID: " << e.what() << "\n";
      continue;
    }
    out << name << "  score " << (r.output.contains("score") ? r.output["score"].dump() : "-");
    if (!r.has_expected) {
      out << "\n";
    } else if (sc.fragile) {
      ++skipped;
      out << (r.diffs.empty() ? "  ok" : "  differs") << " (fragile: not counted)\n";
    } else if (r.diffs.empty()) {
      ++passed;
      out << "  ok\n";
    } else {
      ++failed;
      out << "  FAILED:";
      for (const std::string& d : r.diffs) out << " " << d << ";";
      out << "\n";
    }
  }
  if (passed + failed + invalid > 0) {
    out << passed << " passed, " << failed << " failed, " << invalid << " invalid";
    if (skipped > 0) out << ", " << skipped << " fragile skipped";
    out << " (" << mode_info(mode).name << ")\n";
  }
  if (invalid > 0) {
    out.flush();
    std::cerr << "s2sim: " << dir.string() << ": " << invalid << " invalid scoring case"
              << (invalid == 1 ? "" : "s") << " (listed above)\n";
    return 2;
  }
  return failed > 0 ? 1 : 0;
}

struct ScoreOptions {
  std::string case_path;
  std::string split;
  std::string token;
  std::string data_dir;
  std::string trajectory;
  std::string scorer = "navsim-v1";
  std::string output;
  bool explain = false;
};

void write_output(const ScoreOptions& options, const nlohmann::ordered_json& output) {
  const std::string text = output.dump(2) + "\n";
  if (options.output.empty()) {
    write_standard_output(text);
  } else {
    sim::write_file_atomically(options.output, text);
  }
}

// A stored scene: its metric cache prepared for the mode's version, then the submission scored.
void score_stored_scene(const ScoreOptions& options, Mode mode) {
  if (options.token.empty()) throw InputError("score: --split needs --token TOKEN");
  const scenarios::SceneStore store =
      scenarios::SceneStore::open(scenarios::split_store_path(options.split, options.data_dir));
  const scenarios::Scene scene = store.load(options.token);
  scoring::SceneMaps maps;
  const ScorerVersion version = scorer_version_of(mode);
  const scoring::PreparedScene prepared =
      scoring::prepare_scene(scene, maps.get(scene.map_name), version);
  const scoring::SceneScorer scorer(prepared.context, version, prepared.drivable_map,
                                    prepared.context.pdm_closed_trajectory);
  const scoring::RelativeTrajectory trajectory =
      options.trajectory.empty() ? prepared.context.human_trajectory
                                 : scoring::read_trajectory_file(options.trajectory);
  write_output(options,
               score_with(scorer, trajectory, mode, options.explain, json(), store.path()).output);
}

void run_score(const ScoreOptions& options) {
  const Mode mode = scoring::scoring_mode_option(options.scorer);
  sim::refuse_output_over_input("--output", options.output, "--case", options.case_path);
  sim::refuse_output_over_input("--output", options.output, "--trajectory", options.trajectory);
  if (!options.split.empty()) {
    sim::refuse_output_over_input("--output", options.output, "--split",
                                  scenarios::split_store_path(options.split, options.data_dir));
  }
  if (!options.split.empty()) {
    if (!options.case_path.empty()) throw InputError("score: give --case or --split, not both");
    score_stored_scene(options, mode);
    return;
  }
  if (!options.token.empty()) throw InputError("score: --token needs --split SPLIT");
  if (options.case_path.empty()) {
    throw InputError(
        "score: --case FILE.json, --case DIR or --split SPLIT --token TOKEN is required");
  }
  const std::filesystem::path path(options.case_path);
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    if (options.explain) throw InputError("--explain: needs a single case file, not a folder");
    if (!options.trajectory.empty()) {
      throw InputError("--trajectory: needs a single case file, not a folder");
    }
    const int code = score_folder(path, mode, std::cout);
    std::cout.flush();
    if (code != 0) throw CommandOutcome{code};
    return;
  }
  const scoring::ScoringCase sc = scoring::read_scoring_case(options.case_path);
  if (options.trajectory.empty()) {
    write_output(options, score_case(sc, mode, options.explain).output);
  } else {
    const scoring::RelativeTrajectory t = scoring::read_trajectory_file(options.trajectory);
    write_output(options, score_case(sc, mode, options.explain, &t).output);
  }
}

}  // namespace

void add_score_command(CLI::App& app) {
  auto options = std::make_shared<ScoreOptions>();
  auto* cmd = app.add_subcommand(
      "score",
      "PDM score of a trajectory against a scoring case or a stored scene (NAVSIM v1.1 PDMS or "
      "v2.2 EPDMS)");
  cmd->add_option("--case", options->case_path,
                  "An s2sim-scoring-case/1 file, or a folder of them (then one line per case and "
                  "an 'N passed, M failed, K invalid' summary against the cases' expected values)");
  cmd->add_option("--split", options->split,
                  "A split (name, .yaml definition or .sqlite store): score against its scene "
                  "--token, preparing NAVSIM's metric cache for it");
  cmd->add_option("--token", options->token, "The scene of --split");
  cmd->add_option("--data", options->data_dir,
                  "Directory of the scene stores (default: scenarios/data in the source tree)");
  cmd->add_option("--trajectory", options->trajectory,
                  "The submission: {\"interval\": 0.5, \"poses\": [[x, y, heading], ...]} in the "
                  "t0 rear-axle frame (default: the case's trajectory, or the scene's human "
                  "trajectory)");
  cmd->add_option("--scorer", options->scorer,
                  "navsim-v1 (default), navsim-v2 (after the human filter) or "
                  "navsim-v2-scorer-only (before it)");
  cmd->add_flag("--explain", options->explain,
                "Add the reason for every sub-metric below 1 (object, step, collision class, "
                "corner, TTC projection, comfort signal)");
  cmd->add_option("--output,-o", options->output, "Where to write the JSON (default: stdout)");
  cmd->callback([options] { run_score(*options); });
}

}  // namespace s2sim::app
