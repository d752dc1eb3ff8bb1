#pragma once
// The files of a run folder that every mode writes the same way (docs/formats.md, "Run
// folders"): scores.csv (one row per scene, the mode's columns, NAVSIM's CSV conventions),
// trajectories.json and summary.json, and the table printed after a run. A mode only says what
// its columns are and what each scene's row holds.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <s2sim/scenarios/scene.h>

namespace s2sim::eval {

// A column of scores.csv. A non-empty `header` also puts it into the printed summary table. The
// last column is the scene's score (summary.json's by_map and by_command average it).
struct TableColumn {
  std::string name;
  std::string header = {};
};

// What a run folder's tables are made of, besides the rows.
struct RunTableLayout {
  std::string split_label;
  std::string policy_name;
  std::string scorer_name;
  std::vector<TableColumn> columns;
  std::string average_token;  // the final row's token ("average", "average_all_frames")
};

// One scene as the run folder's tables show it.
struct SceneRow {
  std::string token;
  std::string map_name;
  scenarios::DrivingCommand command = scenarios::DrivingCommand::kUnknown;
  bool valid = false;
  std::string reason = {};  // why the scene is invalid
  bool lost = false;        // not final: the policy could not be asked, --resume runs it again
  std::vector<double> values = {};  // one per column, NaN where there is no number
  double plan_seconds = 0.0;        // the policy's time on the scene (summary.json's timing)
  // The scene's entry of trajectories.json (`token`, then the mode's fields); null: none.
  nlohmann::ordered_json trajectory = nullptr;
};

// The mean of every column over the rows where it is a number (pandas' nanmean with numpy's
// pairwise sum, so the average row matches NAVSIM's to the bit); nullopt where no row has one.
std::vector<std::optional<double>> column_means(std::size_t columns,
                                                const std::vector<SceneRow>& rows);

// scores.csv as NAVSIM writes it with pandas: an unnamed index column, token, valid and the
// columns; floats as Python's repr, NaN as an empty field, booleans True/False; a final row with
// the layout's average token, the column means and valid = whether every scene is valid.
std::string scene_table_csv(const RunTableLayout& layout, const std::vector<SceneRow>& rows);

// summary.json: counts, column means, by_map / by_command scores, invalid scenes and timing.
nlohmann::ordered_json run_summary_json(const RunTableLayout& layout,
                                        const std::vector<SceneRow>& rows, std::size_t resumed,
                                        double wall_seconds, int jobs);

// The human-readable table of means (percentages) of the columns that have a header.
std::string run_summary_table(const RunTableLayout& layout, const std::vector<SceneRow>& rows,
                              double wall_seconds);

// What write_run_tables wrote: summary.json's content and the printed table.
struct RunTables {
  nlohmann::ordered_json summary;
  std::string table;
};

// Writes scores.csv, trajectories.json (unless `with_trajectories` is false) and summary.json
// into `dir`, each atomically.
RunTables write_run_tables(const std::string& dir, const RunTableLayout& layout,
                           const std::vector<SceneRow>& rows, std::size_t resumed,
                           double wall_seconds, int jobs, bool with_trajectories = true);

}  // namespace s2sim::eval
