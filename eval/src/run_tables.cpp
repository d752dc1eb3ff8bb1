#include "s2sim/eval/run_tables.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include <s2sim/policy/python_float.h>
#include <s2sim/sim/atomic_file.h>
#include <s2sim/sim/numpy_arithmetic.h>

namespace s2sim::eval {
namespace {

using nlohmann::ordered_json;

constexpr const char* kTrajectoriesFormat = "s2sim-trajectories/1";

double value(const SceneRow& row, std::size_t column) {
  return row.valid && column < row.values.size() ? row.values[column] : std::nan("");
}

std::string field(double v) {
  return std::isnan(v) ? "" : policy::python_float_repr(v);
}

std::size_t valid_count(const std::vector<SceneRow>& rows) {
  std::size_t valid = 0;
  for (const auto& r : rows) valid += r.valid ? 1 : 0;
  return valid;
}

ordered_json trajectories_json(const std::string& split, const std::vector<SceneRow>& rows) {
  ordered_json j;
  j["format"] = kTrajectoriesFormat;
  j["split"] = split;
  ordered_json list = ordered_json::array();
  for (const SceneRow& r : rows) {
    if (!r.trajectory.is_null()) list.push_back(r.trajectory);
  }
  j["trajectories"] = std::move(list);
  return j;
}

}  // namespace

std::vector<std::optional<double>> column_means(std::size_t columns,
                                                const std::vector<SceneRow>& rows) {
  std::vector<std::optional<double>> means;
  means.reserve(columns);
  for (std::size_t column = 0; column < columns; ++column) {
    // pandas' nanmean: NaN entries become 0, numpy's pairwise sum over all rows, divided by the
    // number of non-NaN entries. Same order, so the average row matches NAVSIM's to the bit.
    std::size_t count = 0;
    for (const SceneRow& row : rows) count += std::isnan(value(row, column)) ? 0 : 1;
    const double sum = numpy::pairwise_sum(0, rows.size(), [&](std::size_t i) {
      const double v = value(rows[i], column);
      return std::isnan(v) ? 0.0 : v;
    });
    means.push_back(count ? std::optional<double>(sum / static_cast<double>(count)) : std::nullopt);
  }
  return means;
}

std::string scene_table_csv(const RunTableLayout& layout, const std::vector<SceneRow>& rows) {
  const std::size_t columns = layout.columns.size();
  std::string out = ",token,valid";
  for (const TableColumn& c : layout.columns) out += "," + c.name;
  out += "\n";
  bool all_valid = true;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const SceneRow& row = rows[i];
    all_valid = all_valid && row.valid;
    out += std::to_string(i) + "," + row.token + "," + (row.valid ? "True" : "False");
    for (std::size_t c = 0; c < columns; ++c) out += "," + field(value(row, c));
    out += "\n";
  }
  out += std::to_string(rows.size()) + "," + layout.average_token + "," +
         (all_valid ? "True" : "False");
  for (const auto& mean : column_means(columns, rows)) {
    out += "," + (mean ? policy::python_float_repr(*mean) : std::string());
  }
  out += "\n";
  return out;
}

ordered_json run_summary_json(const RunTableLayout& layout, const std::vector<SceneRow>& rows,
                              std::size_t resumed, double wall_seconds, int jobs) {
  const std::size_t columns = layout.columns.size();
  ordered_json s;
  s["split"] = layout.split_label;
  s["policy"] = layout.policy_name;
  s["scorer"] = layout.scorer_name;
  const std::size_t valid = valid_count(rows);
  s["scenes"] = rows.size();
  s["valid"] = valid;
  s["invalid"] = rows.size() - valid;
  const auto means = column_means(columns, rows);
  ordered_json metrics;
  for (std::size_t i = 0; i < columns; ++i) {
    metrics[layout.columns[i].name] = means[i] ? ordered_json(*means[i]) : ordered_json(nullptr);
  }
  s["metrics"] = std::move(metrics);
  // Breakdowns a researcher asks for first: where (map) and what (driving command).
  const auto breakdown = [&](auto key_of) {
    std::map<std::string, std::vector<SceneRow>> groups;
    for (const auto& r : rows) {
      SceneRow scores;  // only what the means read
      scores.valid = r.valid;
      scores.values = r.values;
      groups[key_of(r)].push_back(std::move(scores));
    }
    ordered_json out;
    for (const auto& [key, members] : groups) {
      const auto m = column_means(columns, members);
      const bool scored = !m.empty() && m.back();
      out[key] = {{"scenes", members.size()},
                  {"score", scored ? ordered_json(*m.back()) : ordered_json(nullptr)}};
    }
    return out;
  };
  s["by_map"] = breakdown([](const SceneRow& r) { return r.map_name; });
  s["by_command"] = breakdown(
      [](const SceneRow& r) { return std::string(scenarios::driving_command_name(r.command)); });
  ordered_json invalid = ordered_json::array();
  for (const auto& r : rows) {
    if (!r.valid) invalid.push_back({{"token", r.token}, {"reason", r.reason}});
  }
  s["invalid_scenes"] = std::move(invalid);
  double plan_total = 0.0;
  for (const auto& r : rows) plan_total += r.plan_seconds;
  s["timing"] = {{"wall_s", wall_seconds},
                 {"scenes_per_s", wall_seconds > 0 ? rows.size() / wall_seconds : 0.0},
                 {"mean_plan_ms", rows.empty() ? 0.0 : 1e3 * plan_total / rows.size()},
                 {"resumed_scenes", resumed},
                 {"jobs", jobs}};
  return s;
}

std::string run_summary_table(const RunTableLayout& layout, const std::vector<SceneRow>& rows,
                              double wall_seconds) {
  const auto means = column_means(layout.columns.size(), rows);
  char head[256];
  std::snprintf(head, sizeof(head),
                "%s | %s | %s | %zu scenes (%zu valid) | %.1f s (%.1f scenes/s)\n",
                layout.split_label.c_str(), layout.policy_name.c_str(), layout.scorer_name.c_str(),
                rows.size(), valid_count(rows), wall_seconds,
                wall_seconds > 0 ? rows.size() / wall_seconds : 0.0);
  std::string header, values;
  for (std::size_t i = 0; i < layout.columns.size(); ++i) {
    if (layout.columns[i].header.empty()) continue;
    char h[16], v[16];
    std::snprintf(h, sizeof(h), "%7s", layout.columns[i].header.c_str());
    if (means[i]) {
      std::snprintf(v, sizeof(v), "%7.1f", 100.0 * *means[i]);
    } else {
      std::snprintf(v, sizeof(v), "%7s", "-");
    }
    header += h;
    values += v;
  }
  return std::string(head) + header + "\n" + values + "\n";
}

RunTables write_run_tables(const std::string& dir, const RunTableLayout& layout,
                           const std::vector<SceneRow>& rows, std::size_t resumed,
                           double wall_seconds, int jobs, bool with_trajectories) {
  const std::filesystem::path folder(dir);
  sim::write_file_atomically((folder / "scores.csv").string(), scene_table_csv(layout, rows));
  if (with_trajectories) {
    sim::write_file_atomically((folder / "trajectories.json").string(),
                               trajectories_json(layout.split_label, rows).dump(1) + "\n");
  }
  RunTables out;
  out.summary = run_summary_json(layout, rows, resumed, wall_seconds, jobs);
  sim::write_file_atomically((folder / "summary.json").string(), out.summary.dump(2) + "\n");
  out.table = run_summary_table(layout, rows, wall_seconds);
  return out;
}

}  // namespace s2sim::eval
