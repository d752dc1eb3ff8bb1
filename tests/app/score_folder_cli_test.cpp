// `s2sim score --case DIR` with invalid cases among good ones: each invalid file is reported with
// its reason, the rest are still scored, and the summary and exit code say so.

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "cli_run.h"

namespace s2sim {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using s2sim::cli_test::CommandResult;

const fs::path kCases = fs::path(S2SIM_SHARED_DIR) / "reference/vectors/scoring_cases";

class ScoreFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("s2sim_score_folder_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "cases");
  }
  void TearDown() override { fs::remove_all(dir_); }
  CommandResult run(const std::string& args) const {
    return s2sim::cli_test::run_s2sim(args, dir_);
  }
  static json read_json(const fs::path& p) {
    std::ifstream in(p);
    return json::parse(in);
  }
  fs::path dir_;
};

TEST_F(ScoreFolder, InvalidCasesAreReportedAndTheOthersScored) {
  const fs::path cases = dir_ / "cases";
  // In name order: a broken field, a good case, a file that is not JSON, a tampered case.
  json broken = read_json(kCases / "008_nc_static_cone_half.json");
  broken["map"]["polygons"][1]["points"] = json::array({{0.0, 0.0}, {1.0, 0.0}});
  std::ofstream(cases / "a_broken.json") << broken.dump();
  fs::copy_file(kCases / "008_nc_static_cone_half.json", cases / "b_good.json");
  std::ofstream(cases / "c_truncated.json") << "{\"format\": ";
  json tampered = read_json(kCases / "059_tlc_run_red_light.json");
  tampered["expected"]["navsim-v1"]["score"] = 0.5;
  std::ofstream(cases / "d_tampered.json") << tampered.dump();

  const CommandResult r = run("score --case " + cases.string());
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  const std::string broken_line = "a_broken  INVALID: " + (cases / "a_broken.json").string() +
                                  ": map.polygons[1].points: needs at least 3 points, got 2\n";
  EXPECT_EQ(r.out.find(broken_line), 0u) << r.out;
  EXPECT_NE(r.out.find("\nb_good  score 0.2916666666666667  ok\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\nc_truncated  INVALID: " + (cases / "c_truncated.json").string() + ":"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("\nd_tampered  score 1.0  FAILED: score 1.0 (expected 0.5);\n"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("\n1 passed, 1 failed, 2 invalid (navsim-v1)\n"), std::string::npos)
      << r.out;
  EXPECT_EQ(r.err, "s2sim: " + cases.string() + ": 2 invalid scoring cases (listed above)\n");
}

TEST_F(ScoreFolder, OneGoodOneBrokenCase) {
  const fs::path cases = dir_ / "cases";
  fs::copy_file(kCases / "008_nc_static_cone_half.json", cases / "good.json");
  json v1_only = read_json(kCases / "008_nc_static_cone_half.json");
  v1_only["prepared_for"] = "navsim-v1";
  std::ofstream(cases / "v1_only.json") << v1_only.dump();
  // Scored with v2, the case prepared for v1 is invalid; the good one passes.
  const CommandResult r = run("score --case " + cases.string() + " --scorer navsim-v2");
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.out.find("good  score 0.32142857142857145  ok\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("v1_only  INVALID: " + (cases / "v1_only.json").string() +
                       ": prepared for navsim-v1"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("1 passed, 0 failed, 1 invalid (navsim-v2)\n"), std::string::npos) << r.out;
  EXPECT_EQ(r.err, "s2sim: " + cases.string() + ": 1 invalid scoring case (listed above)\n");

  // Without the broken one: exit 0.
  fs::remove(cases / "v1_only.json");
  const CommandResult good = run("score --case " + cases.string() + " --scorer navsim-v2");
  EXPECT_EQ(good.exit_code, 0) << good.out << good.err;
  EXPECT_NE(good.out.find("1 passed, 0 failed, 0 invalid (navsim-v2)\n"), std::string::npos);
  EXPECT_EQ(good.err, "");
}

}  // namespace
}  // namespace s2sim
