#include <cmath>

#include <gtest/gtest.h>

#include <s2sim/eval/score_table.h>

namespace s2sim::eval {
namespace {

ScoreRow v1_row(const char* token, double nc, double dac, double ep, double ttc, double c,
                double ddc) {
  ScoreRow row;
  row.token = token;
  row.valid = true;
  row.scores.no_at_fault_collisions = nc;
  row.scores.drivable_area_compliance = dac;
  row.scores.ego_progress = ep;
  row.scores.time_to_collision_within_bound = ttc;
  row.scores.comfort = c;
  row.scores.driving_direction_compliance = ddc;
  row.scores.score = nc * dac * (5 * ep + 5 * ttc + 2 * c) / 12;
  return row;
}

// The expected text is what NAVSIM's run_pdm_score.py writes for these rows (pandas 1.5 to_csv
// of the DataFrame with its "average" row), produced with Debian's pandas.
TEST(ScoreTable, V1CsvMatchesNavsimsPandasOutput) {
  std::vector<ScoreRow> rows = {v1_row("tok0", 1.0, 1.0, 0.8731, 1.0, 1.0, 1.0),
                                v1_row("tok1", 0.5, 1.0, 0.0, 0.0, 1.0, 0.5)};
  ScoreRow bad;
  bad.token = "bad";
  rows.push_back(bad);
  rows.push_back(v1_row("tok2", 1.0, 0.0, 0.0, 1.0, 0.0, 1.0));
  rows.push_back(v1_row("tok3", 1.0, 1.0, 1.0 / 3.0, 1.0, 1.0, 1.0));
  EXPECT_EQ(score_table_csv(scoring::ScoringMode::kNavsimV1, rows),
            ",token,valid,no_at_fault_collisions,drivable_area_compliance,ego_progress,"
            "time_to_collision_within_bound,comfort,driving_direction_compliance,score\n"
            "0,tok0,True,1.0,1.0,0.8731,1.0,1.0,1.0,0.9471250000000001\n"
            "1,tok1,True,0.5,1.0,0.0,0.0,1.0,0.5,0.08333333333333333\n"
            "2,bad,False,,,,,,,\n"
            "3,tok2,True,1.0,0.0,0.0,1.0,0.0,1.0,0.0\n"
            "4,tok3,True,1.0,1.0,0.3333333333333333,1.0,1.0,1.0,0.7222222222222222\n"
            "5,average,False,0.875,0.75,0.3016083333333333,0.75,0.75,0.875,0.4381701388888889\n");
}

TEST(ScoreTable, V2HeaderAverageTokenAndEcSkippedWhereNaN) {
  ScoreRow a;
  a.token = "a";
  a.valid = true;
  a.scores.two_frame_extended_comfort = std::nan("");
  a.scores.score = 0.5;
  ScoreRow b = a;
  b.token = "b";
  b.scores.two_frame_extended_comfort = 0.0;
  b.scores.score = 0.25;
  const std::string csv = score_table_csv(scoring::ScoringMode::kNavsimV2, {a, b});
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            ",token,valid,no_at_fault_collisions,drivable_area_compliance,"
            "driving_direction_compliance,traffic_light_compliance,ego_progress,"
            "time_to_collision_within_bound,lane_keeping,history_comfort,"
            "two_frame_extended_comfort,score");
  EXPECT_NE(csv.find("0,a,True,1.0,1.0,1.0,1.0,1.0,1.0,1.0,1.0,,0.5\n"), std::string::npos) << csv;
  // EC mean over the one scene that has it; score mean over both.
  EXPECT_NE(csv.find("2,average_all_frames,True,1.0,1.0,1.0,1.0,1.0,1.0,1.0,1.0,0.0,0.375\n"),
            std::string::npos)
      << csv;
}

TEST(ScoreTable, MeansUseNumpysPairwiseSummation) {
  // 0.1 summed 1000 times sequentially is 99.9999999999986; numpy's pairwise sum gives
  // 100.00000000000001 and np.full(1000, 0.1).mean() is 0.10000000000000002 (numpy 1.24).
  std::vector<ScoreRow> rows(1000);
  for (auto& r : rows) {
    r.valid = true;
    r.scores.score = 0.1;
  }
  const auto means = column_means(scoring::ScoringMode::kNavsimV1, rows);
  ASSERT_TRUE(means.back().has_value());
  EXPECT_EQ(*means.back(), 0.10000000000000002);
}

}  // namespace
}  // namespace s2sim::eval
