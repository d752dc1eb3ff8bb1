#pragma once

#include <optional>
#include <string>
#include <vector>

#include <s2sim/scoring/aggregation.h>
#include <s2sim/scoring/score_columns.h>

namespace s2sim::eval {

// One row of a run's score table: a scene and its scores (absent when the scene is invalid).
struct ScoreRow {
  std::string token;
  bool valid = false;
  scoring::SubScores scores;
};

// The mean of every metric column over the rows where it is a number (NAVSIM's
// DataFrame.mean(skipna=True) over valid scenes; v2's EC skips scenes without a predecessor).
// nullopt where no row has a number.
std::vector<std::optional<double>> column_means(scoring::ScoringMode mode,
                                                const std::vector<ScoreRow>& rows);

// The table as NAVSIM writes it with pandas: an unnamed index column, then token, valid and the
// mode's metric columns in NAVSIM's order; floats as Python's repr, NaN as an empty field,
// booleans True/False; a final row with token "average" (v1) or "average_all_frames" (v2) holding
// the column means, valid = whether every scene is valid.
std::string score_table_csv(scoring::ScoringMode mode, const std::vector<ScoreRow>& rows);

// The average row's token for the mode.
std::string average_row_token(scoring::ScoringMode mode);

}  // namespace s2sim::eval
