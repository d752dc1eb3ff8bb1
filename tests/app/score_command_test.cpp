// `s2sim score` run as a user runs it: the built binary on the reference scoring cases and on
// broken copies of them; exit codes, stdout and stderr checked.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include "cli_run.h"

namespace s2sim {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kCases = fs::path(S2SIM_SHARED_DIR) / "reference/vectors/scoring_cases";

using s2sim::cli_test::CommandResult;
using s2sim::cli_test::read_text;

json read_json(const fs::path& p) {
  std::ifstream in(p);
  return json::parse(in);
}

class ScoreCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("s2sim_score_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  CommandResult run(const std::string& args) const {
    return s2sim::cli_test::run_s2sim(args, dir_);
  }

  fs::path dir_;
};

TEST_F(ScoreCommand, EveryReferenceCaseMatchesNavsimInAllModes) {
  for (const std::string mode : {"navsim-v1", "navsim-v2", "navsim-v2-scorer-only"}) {
    const CommandResult r = run("score --case " + kCases.string() + " --scorer " + mode);
    EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("24 passed, 0 failed, 0 invalid (" + mode + ")"), std::string::npos)
        << r.out;
  }
}

TEST_F(ScoreCommand, OneCaseGivesTheExpectedBlocksKeysAndValues) {
  const fs::path file = kCases / "008_nc_static_cone_half.json";
  const json expected = read_json(file)["expected"];
  for (const std::string mode : {"navsim-v1", "navsim-v2"}) {
    const CommandResult r = run("score --case " + file.string() + " --scorer " + mode);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json got = json::parse(r.out);
    ASSERT_EQ(got.size(), expected[mode].size()) << got.dump();
    for (const auto& [key, value] : expected[mode].items()) {
      ASSERT_TRUE(got.contains(key)) << key;
      if (value.is_null()) {
        EXPECT_TRUE(got[key].is_null()) << key;
      } else {
        EXPECT_NEAR(got[key].get<double>(), value.get<double>(), 1e-9) << mode << " " << key;
      }
    }
  }
}

TEST_F(ScoreCommand, ExplainSaysWhatWentWrong) {
  const CommandResult r =
      run("score --case " + (kCases / "008_nc_static_cone_half.json").string() + " --explain");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json got = json::parse(r.out);
  const std::string nc = got["explain"]["no_at_fault_collisions"].get<std::string>();
  EXPECT_NE(nc.find("STOPPED_TRACK_COLLISION with traffic_cone 'cone_1'"), std::string::npos) << nc;
  EXPECT_NE(nc.find("step 26"), std::string::npos) << nc;
  EXPECT_TRUE(got["explain"].contains("time_to_collision_within_bound"));
  EXPECT_FALSE(got["explain"].contains("comfort"));
}

TEST_F(ScoreCommand, AFolderWithAWrongExpectedValueFails) {
  fs::create_directories(dir_ / "cases");
  for (const char* name : {"001_sanity_follow_pdm_empty.json", "008_nc_static_cone_half.json"}) {
    fs::copy_file(kCases / name, dir_ / "cases" / name);
  }
  json doc = read_json(kCases / "059_tlc_run_red_light.json");
  doc["expected"]["navsim-v1"]["score"] = 0.5;
  std::ofstream(dir_ / "cases" / "059_tampered.json") << doc.dump();
  const CommandResult r = run("score --case " + (dir_ / "cases").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("059_tampered  score 1.0  FAILED: score 1.0 (expected 0.5);"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("2 passed, 1 failed, 0 invalid (navsim-v1)"), std::string::npos) << r.out;
}

TEST_F(ScoreCommand, BadInputIsOneLineAndExitCodeTwo) {
  json doc = read_json(kCases / "008_nc_static_cone_half.json");
  doc["map"]["polygons"][1]["points"] = json::array({{0.0, 0.0}, {1.0, 0.0}});
  const fs::path bad = dir_ / "bad.json";
  std::ofstream(bad) << doc.dump();
  const CommandResult r = run("score --case " + bad.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  EXPECT_NE(r.err.find("bad.json: map.polygons[1].points: needs at least 3 points"),
            std::string::npos)
      << r.err;

  const CommandResult unknown = run("score --case " + bad.string() + " --scorer navsim-v3");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("--scorer"), std::string::npos);

  const CommandResult missing = run("score");
  EXPECT_EQ(missing.exit_code, 2);
}

TEST_F(ScoreCommand, WritesTheOutputFile) {
  const fs::path out = dir_ / "score.json";
  const CommandResult r = run("score --case " + (kCases / "005_ep_agent_slower.json").string() +
                              " --output " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_NEAR(read_json(out)["ego_progress"].get<double>(), 0.8177139268009951, 1e-9);
}

}  // namespace
}  // namespace s2sim
