#include "s2sim/eval/score_table.h"

#include <cmath>

#include <s2sim/eval/run_tables.h>

namespace s2sim::eval {
namespace {

// The rows as the run folder's tables take them: the mode's columns in NAVSIM's order.
std::vector<SceneRow> table_rows(scoring::ScoringMode mode, const std::vector<ScoreRow>& rows) {
  std::vector<SceneRow> out;
  out.reserve(rows.size());
  for (const ScoreRow& row : rows) {
    SceneRow r;
    r.token = row.token;
    r.valid = row.valid;
    for (std::string_view column : scoring::score_columns(mode)) {
      r.values.push_back(
          row.valid ? scoring::score_column_value(row.scores, column).value_or(std::nan(""))
                    : std::nan(""));
    }
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace

std::string average_row_token(scoring::ScoringMode mode) {
  return mode == scoring::ScoringMode::kNavsimV1 ? "average" : "average_all_frames";
}

std::vector<std::optional<double>> column_means(scoring::ScoringMode mode,
                                                const std::vector<ScoreRow>& rows) {
  return column_means(scoring::score_columns(mode).size(), table_rows(mode, rows));
}

std::string score_table_csv(scoring::ScoringMode mode, const std::vector<ScoreRow>& rows) {
  RunTableLayout layout;
  for (std::string_view column : scoring::score_columns(mode)) {
    layout.columns.push_back({std::string(column)});
  }
  layout.average_token = average_row_token(mode);
  return scene_table_csv(layout, table_rows(mode, rows));
}

}  // namespace s2sim::eval
