#include <cmath>

#include <gtest/gtest.h>

#include <s2sim/eval/run_folder.h>
#include <s2sim/replay/run_comparison.h>
#include <s2sim/sim/input_error.h>

#include "run_fixture.h"

namespace s2sim::replay_test {
namespace {

namespace fs = std::filesystem;
using replay::CompareOptions;

// Base run A and run B on five scenes; B's third scene is invalid, so four are paired.
// Scores (NC * DAC * (5 EP + 5 TTC + 2 C) / 12):
//   t1: A 1,          B EP 0.4 (9/12)  : B loses
//   t2: A EP 0.5,     B 1               : B wins
//   t3: A 1,          B invalid         : not paired
//   t4: A NC 0,       B 1               : B wins
//   t5: A 1,          B 1               : tie
class Compare : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = scratch_dir("compare");
    write_run(dir_ / "a", "constant_velocity",
              {{"0000000000000001"},
               {"0000000000000002", true, 1, 1, 0.5, 1, 1},
               {"0000000000000003"},
               {"0000000000000004", true, 0, 1, 1, 1, 1},
               {"0000000000000005"}});
    write_run(dir_ / "b", "pdm_closed",
              {{"0000000000000001", true, 1, 1, 0.4, 1, 1},
               {"0000000000000002"},
               {"0000000000000003", false},
               {"0000000000000004"},
               {"0000000000000005"}});
    runs_ = {eval::read_run_folder((dir_ / "a").string()),
             eval::read_run_folder((dir_ / "b").string())};
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
  std::vector<eval::RunFolder> runs_;
};

TEST_F(Compare, PairsOnlyScenesValidInBothAndCountsWinsLossesTies) {
  CompareOptions options;
  options.bootstrap.resamples = 2'000;
  const replay::Comparison c = replay::compare_runs(runs_, {}, options);
  ASSERT_EQ(c.columns, (std::vector<std::string>{
                           "no_at_fault_collisions", "drivable_area_compliance", "ego_progress",
                           "time_to_collision_within_bound", "comfort", "score"}));
  ASSERT_EQ(c.pairs.size(), 1u);
  const replay::PairedComparison& p = c.pairs[0];
  EXPECT_EQ(p.paired, 4u);
  EXPECT_EQ(p.not_paired, 1u);
  // Score: A = {1, 9.5/12, 0, 1}, B = {9/12, 1, 1, 1}; differences {-3/12, 2.5/12, 1, 0}.
  EXPECT_NEAR(p.mean_difference.back(), (-3.0 / 12 + 2.5 / 12 + 1.0) / 4, 1e-12);
  EXPECT_EQ(p.wins.back().wins, 2u);
  EXPECT_EQ(p.wins.back().losses, 1u);
  EXPECT_EQ(p.wins.back().ties, 1u);
  EXPECT_DOUBLE_EQ(p.p_value.back(), 1.0);  // 2 * P(X <= 1), n = 3: 2 * 4/8
  // EP: A = {1, 0.5, 1, 1}, B = {0.4, 1, 1, 1}: mean difference (-0.6 + 0.5) / 4.
  EXPECT_NEAR(p.mean_difference[2], -0.025, 1e-12);
  // NC: one win (t4), no loss: sign test 2 * 1/2 = 1.
  EXPECT_EQ(p.wins[0].wins, 1u);
  EXPECT_EQ(p.wins[0].losses, 0u);
  // The score interval holds the mean difference; bounds are means of resamples, so within
  // the smallest and largest difference.
  EXPECT_LE(p.interval.back().low, p.mean_difference.back());
  EXPECT_GE(p.interval.back().high, p.mean_difference.back());
  EXPECT_GE(p.interval.back().low, -3.0 / 12 - 1e-12);
  EXPECT_LE(p.interval.back().high, 1.0 + 1e-12);
  // Run means are each run's own table: A over its 5 valid scenes, B over its 4.
  EXPECT_NEAR(c.runs[0].means.back(), (1 + 9.5 / 12 + 1 + 0 + 1) / 5, 1e-12);
  EXPECT_NEAR(c.runs[1].means.back(), (9.0 / 12 + 3) / 4, 1e-12);
  EXPECT_EQ(c.runs[1].valid, 4u);
  // The one loss is t1.
  ASSERT_EQ(p.largest_losses.size(), 1u);
  EXPECT_EQ(p.largest_losses[0].token, "0000000000000001");
  EXPECT_NEAR(p.largest_losses[0].other_score, 0.75, 1e-12);
}

TEST_F(Compare, BreakdownsByMapAndCommandFollowTheSceneGroups) {
  replay::SceneGroups groups;
  groups.tokens = {"0000000000000001", "0000000000000002", "0000000000000003", "0000000000000004",
                   "0000000000000005"};
  groups.map_names = {"grid3", "grid3", "grid3", "town", "town"};
  groups.commands = {"straight", "left", "left", "unknown", "left"};
  CompareOptions options;
  options.bootstrap.resamples = 100;
  const replay::PairedComparison p = replay::compare_runs(runs_, groups, options).pairs[0];
  ASSERT_EQ(p.by_map.size(), 2u);
  EXPECT_EQ(p.by_map[0].key, "grid3");
  EXPECT_EQ(p.by_map[0].paired, 2u);  // t3 is not paired
  EXPECT_NEAR(p.by_map[0].base_score, (1 + 9.5 / 12) / 2, 1e-12);
  EXPECT_NEAR(p.by_map[1].other_score, 1.0, 1e-12);
  EXPECT_EQ(p.by_map[1].wins.wins, 1u);
  EXPECT_EQ(p.by_map[1].wins.ties, 1u);
  // NAVSIM's command order, not alphabetical.
  ASSERT_EQ(p.by_command.size(), 3u);
  EXPECT_EQ(p.by_command[0].key, "left");
  EXPECT_EQ(p.by_command[1].key, "straight");
  EXPECT_EQ(p.by_command[2].key, "unknown");
  EXPECT_EQ(p.by_command[0].paired, 2u);
  EXPECT_EQ(p.largest_losses[0].map_name, "grid3");
}

TEST_F(Compare, MarkdownIsTheSameBytesEveryTimeAndHoldsTheTable) {
  CompareOptions options;
  options.bootstrap.resamples = 500;
  options.labels = {"CV", "PDM"};
  const std::string a = replay::format_comparison(replay::compare_runs(runs_, {}, options),
                                                  replay::TableFormat::kMarkdown);
  const std::string b = replay::format_comparison(replay::compare_runs(runs_, {}, options),
                                                  replay::TableFormat::kMarkdown);
  EXPECT_EQ(a, b);
  EXPECT_NE(a.find("| run | scenes | valid | NC | DAC | EP | TTC | Comf | PDMS |"),
            std::string::npos);
  // A's PDMS: (1 + 0.7917 + 1 + 0 + 1) / 5 = 75.8%; the mean difference +23.96 points.
  EXPECT_NE(a.find("| CV | 5 | 5 | 80.0 | 100.0 | 90.0 | 100.0 | 100.0 | 75.8 |"),
            std::string::npos)
      << a;
  EXPECT_NE(
      a.find("| PDM − CV | 4 | Δ | +25.00 | +0.00 | -2.50 | +0.00 | +0.00 | +23.96 | 2/1/1 |"),
      std::string::npos)
      << a;
  EXPECT_NE(a.find("`s2sim replay " + (dir_ / "b").string() + " 0000000000000001`"),
            std::string::npos);
  const std::string latex = replay::format_comparison(replay::compare_runs(runs_, {}, options),
                                                      replay::TableFormat::kLatex);
  EXPECT_NE(latex.find("CV & 80.0 & 100.0 & 90.0 & 100.0 & 100.0 & 75.8 \\\\"), std::string::npos)
      << latex;
}

// B loses on t1 only: it is listed; with --worst 0 there is no list at all, not a "none".
TEST_F(Compare, ListsTheLargestLossesUnlessAskedForNone) {
  CompareOptions options;
  options.bootstrap.resamples = 100;
  options.labels = {"CV", "PDM"};
  const std::string listed = replay::format_comparison(replay::compare_runs(runs_, {}, options),
                                                       replay::TableFormat::kMarkdown);
  EXPECT_NE(listed.find("**Largest PDMS losses**, PDM − CV:"), std::string::npos) << listed;
  EXPECT_NE(listed.find("| `0000000000000001` | - | - | 100.0 | 75.0 | -25.00 |"),
            std::string::npos)
      << listed;
  options.worst = 0;
  const std::string none = replay::format_comparison(replay::compare_runs(runs_, {}, options),
                                                     replay::TableFormat::kMarkdown);
  EXPECT_EQ(none.find("Largest"), std::string::npos) << none;
  EXPECT_EQ(none.find("scores no scene lower"), std::string::npos) << none;
}

std::string compare_error(const std::vector<eval::RunFolder>& runs,
                          const CompareOptions& options = {}) {
  try {
    replay::check_comparable(runs, options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST_F(Compare, RefusesOtherSplitsAndModesNamingTheFieldAndBothValues) {
  write_run(dir_ / "c", "cv", {{"0000000000000001"}}, "navsim-v1", "def456");
  auto other_split = runs_;
  other_split[1] = eval::read_run_folder((dir_ / "c").string());
  const std::string e = compare_error(other_split);
  EXPECT_NE(e.find("split.hash differs: " + (dir_ / "a").string() + " has \"abc123\", " +
                   (dir_ / "c").string() + " has \"def456\""),
            std::string::npos)
      << e;
  auto other_mode = runs_;
  other_mode[1].mode = scoring::ScoringMode::kNavsimV2;
  EXPECT_NE(compare_error(other_mode)
                .find("scorer.mode differs: " + (dir_ / "a").string() + " has \"navsim-v1\", " +
                      (dir_ / "b").string() + " has \"navsim-v2\""),
            std::string::npos);
  CompareOptions three_labels;
  three_labels.labels = {"x", "y", "z"};
  EXPECT_EQ(compare_error(runs_, three_labels), "compare: --labels: 3 labels for 2 runs");
  EXPECT_EQ(compare_error({runs_[0]}), "compare: give at least two run folders");
}

TEST_F(Compare, ConsecutivePairsEachRunWithThePreviousOne) {
  runs_.push_back(runs_[0]);
  CompareOptions options;
  options.bootstrap.resamples = 100;
  options.consecutive = true;
  const replay::Comparison c = replay::compare_runs(runs_, {}, options);
  ASSERT_EQ(c.pairs.size(), 2u);
  EXPECT_EQ(c.pairs[1].base, 1u);
  EXPECT_EQ(c.pairs[1].other, 2u);
  EXPECT_NEAR(c.pairs[1].mean_difference.back(), -c.pairs[0].mean_difference.back(), 1e-12);
  // Two runs of one policy get numbered labels.
  EXPECT_EQ(c.runs[0].label, "constant_velocity #1");
  EXPECT_EQ(c.runs[2].label, "constant_velocity #3");
}

}  // namespace
}  // namespace s2sim::replay_test

namespace s2sim::replay_test {
namespace {

TEST(TableColumns, V1LeavesOutDdcAndV2ShowsEveryColumnWithNavsimsNames) {
  using scoring::ScoringMode;
  std::string v1, v2, scorer_only;
  for (const std::string& c : replay::table_columns(ScoringMode::kNavsimV1)) {
    v1 += replay::column_abbreviation(c, ScoringMode::kNavsimV1) + " ";
  }
  for (const std::string& c : replay::table_columns(ScoringMode::kNavsimV2)) {
    v2 += replay::column_abbreviation(c, ScoringMode::kNavsimV2) + " ";
  }
  for (const std::string& c : replay::table_columns(ScoringMode::kNavsimV2ScorerOnly)) {
    scorer_only += replay::column_abbreviation(c, ScoringMode::kNavsimV2ScorerOnly) + " ";
  }
  EXPECT_EQ(v1, "NC DAC EP TTC Comf PDMS ");
  EXPECT_EQ(v2, "NC DAC DDC TLC EP TTC LK HC EC EPDMS ");
  EXPECT_EQ(scorer_only, "NC DAC DDC TLC EP TTC LK HC EPDMS ");
}

}  // namespace
}  // namespace s2sim::replay_test
