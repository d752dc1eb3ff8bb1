// The run folder with a mode of the test's own (the SceneRunner interface a closed-loop mode
// implements): invalid scenes are rows and the run goes on; a bug ends the run naming the scene,
// and --resume completes it from the journal.

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>

#include <s2sim/eval/fill_run_folder.h>
#include <s2sim/scenarios/scene_codec.h>
#include <s2sim/scenarios/scene_store.h>
#include <s2sim/sim/input_error.h>

#include "../scenarios/test_scenes.h"

namespace s2sim::eval {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

using scenarios::testing::TempDir;

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Three scenes (valid ones for the store); only their tokens and t0 matter to the test's mode.
std::string make_store(const TempDir& dir) {
  const std::string path = dir.file("tiny.sqlite");
  scenarios::StoreMetadata meta;
  meta.split_name = "tiny";
  scenarios::SceneStoreWriter writer(path, meta);
  for (const char* token : {"00000000000000a1", "00000000000000b2", "00000000000000c3"}) {
    scenarios::Scene s;
    s.token = token;
    s.log_name = "tiny-log";
    s.map_name = "straight";
    s.ego_vehicle_id = "pacifica.0";
    s.t0_us = 1'000'000 * static_cast<std::int64_t>(token[15] - '0');
    for (int i = 0; i < scenarios::kNumSamples; ++i) {
      s.ego[static_cast<std::size_t>(i)].x = 100.0 + (i - scenarios::kCurrentSample);
      s.ego[static_cast<std::size_t>(i)].vx = 10.0;
    }
    s.route_roadblock_ids = {"AB"};
    s.ego_at_t0 = {"ego", "pacifica", "AB_1", 104.0, 10.0, {"AB"}, std::nullopt};
    scenarios::quantise_for_storage(s);
    writer.add(s);
  }
  writer.commit();
  return path;
}

// A mode whose score is the scene's t0 in seconds / 10; scene b2 is invalid (its input, say), or
// with `bug_on` set a scene throws std::out_of_range as a broken invariant would.
class TinyMode final : public SceneRunner {
 public:
  std::string bug_on;
  std::atomic<int> computed{0};

  void open(const scenarios::SceneStore&,
            const std::vector<scenarios::SceneSummary>& scenes) override {
    scenes_ = &scenes;
  }
  ordered_json scorer_manifest() const override { return {{"mode", "tiny"}}; }
  ordered_json manifest_sections() const override { return {{"tiny", {{"version", 1}}}}; }
  RunTableLayout layout() const override {
    return {"", "tiny-policy", "tiny", {{"t0_tenths", "T0"}, {"score", "S"}}, "average"};
  }
  void start(int, const RunLog&) override {}

  SceneOutcome run_scene(std::size_t i) override {
    const scenarios::SceneSummary& s = (*scenes_)[i];
    if (s.token == bug_on) throw std::out_of_range("tiny: index 7 past the end");
    ++computed;
    const bool valid = s.token != "00000000000000b2";
    const double v = static_cast<double>(s.t0_us) / 1e7;
    SceneOutcome out;
    out.row = row(s, valid, v);
    out.journal_entry = {{"token", s.token}, {"valid", valid}, {"value", v}};
    return out;
  }
  JournalKey check_journal_entry(const nlohmann::json& entry,
                                 const std::string& where) const override {
    if (!entry.contains("value")) throw InputError(where + ": no value");
    return {entry.at("token").get<std::string>(), false};
  }
  SceneRow resume_scene(std::size_t i, const nlohmann::json& entry, const std::string&) override {
    return row((*scenes_)[i], entry.at("valid").get<bool>(), entry.at("value").get<double>());
  }

 private:
  static SceneRow row(const scenarios::SceneSummary& s, bool valid, double v) {
    SceneRow r;
    r.token = s.token;
    r.map_name = s.map_name;
    r.valid = valid;
    if (!valid) r.reason = "tiny: scene b2 has no route";
    r.values = {valid ? v : std::nan(""), valid ? v : std::nan("")};
    r.trajectory = {{"token", s.token}};
    return r;
  }
  const std::vector<scenarios::SceneSummary>* scenes_ = nullptr;
};

RunFolderOptions options(const std::string& store, const std::string& run_dir) {
  RunFolderOptions o;
  o.store_path = store;
  o.split_label = "tiny";
  o.run_dir = run_dir;
  o.jobs = 1;  // scenes in split order, so the bug comes after a1 and before c3
  o.progress = ProgressDisplay::kNone;
  return o;
}

TEST(FillRunFolder, AnInvalidSceneIsARowAndTheRunGoesOn) {
  TempDir dir;
  TinyMode mode;
  const RunFolderResult r = fill_run_folder(options(make_store(dir), dir.file("run")), mode);
  ASSERT_EQ(r.rows.size(), 3u);
  EXPECT_EQ(mode.computed.load(), 3);
  EXPECT_EQ(read(dir.file("run/scores.csv")),
            ",token,valid,t0_tenths,score\n"
            "0,00000000000000a1,True,0.1,0.1\n"
            "1,00000000000000b2,False,,\n"
            "2,00000000000000c3,True,0.3,0.3\n"
            "3,average,False,0.2,0.2\n");
  EXPECT_EQ(r.summary["invalid_scenes"][0]["reason"], "tiny: scene b2 has no route");
  EXPECT_EQ(r.summary["by_map"]["straight"]["score"].get<double>(), 0.2);
  const ordered_json manifest = ordered_json::parse(read(dir.file("run/manifest.json")));
  EXPECT_EQ(manifest["scorer"]["mode"], "tiny");
  EXPECT_EQ(manifest["tiny"]["version"], 1);
  EXPECT_NE(r.table.find("     T0      S\n   20.0   20.0\n"), std::string::npos) << r.table;
}

TEST(FillRunFolder, ABugEndsTheRunNamingTheSceneAndResumeCompletesIt) {
  TempDir dir;
  const std::string store = make_store(dir);
  TinyMode buggy;
  buggy.bug_on = "00000000000000b2";
  try {
    fill_run_folder(options(store, dir.file("run")), buggy);
    FAIL() << "a bug passed for an invalid scene";
  } catch (const InputError& e) {
    FAIL() << "a bug reported as bad input: " << e.what();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "scene 00000000000000b2: internal error: tiny: index 7 past the end (the run "
              "stops; " +
                  dir.file("run") + "/journal.jsonl keeps the finished scenes)");
  }
  EXPECT_FALSE(fs::exists(dir.file("run/scores.csv")));
  EXPECT_NE(read(dir.file("run/run.log")).find("internal error: tiny: index 7"), std::string::npos);

  TinyMode fixed;
  RunFolderOptions again = options(store, dir.file("run"));
  again.resume = true;
  const RunFolderResult r = fill_run_folder(again, fixed);
  EXPECT_EQ(r.resumed, 1u);             // a1 from the journal
  EXPECT_EQ(fixed.computed.load(), 2);  // b2 and c3
  TempDir fresh_dir;
  TinyMode fresh;
  fill_run_folder(options(store, fresh_dir.file("run")), fresh);
  EXPECT_EQ(read(dir.file("run/scores.csv")), read(fresh_dir.file("run/scores.csv")));
}

}  // namespace
}  // namespace s2sim::eval
