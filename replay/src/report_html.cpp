#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <s2sim/replay/replay_selection.h>
#include <s2sim/replay/report.h>
#include <s2sim/replay/scene_replay.h>
#include <s2sim/sim/atomic_file.h>

#include "number_text.h"
#include "report_assets.h"

namespace s2sim::replay {
namespace {

namespace fs = std::filesystem;

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void summary_section(std::ostringstream& h, const Comparison& c) {
  h << "<h2>Summary</h2>\n<table><thead><tr><th>run</th><th>scenes</th><th>valid</th>";
  for (const std::string& col : c.columns)
    h << "<th>" << column_abbreviation(col, c.mode) << "</th>";
  h << "</tr></thead><tbody>\n";
  for (const RunSummary& r : c.runs) {
    h << "<tr><td>" << html_escape(r.label) << "</td><td>" << r.scenes << "</td><td>" << r.valid
      << "</td>";
    for (const double m : r.means) h << "<td>" << fixed_decimals(100 * m, 1) << "</td>";
    h << "</tr>\n";
  }
  h << "</tbody></table>\n";
  if (c.pairs.empty()) return;
  h << "<p>Paired differences in percentage points over the scenes valid in both runs, 95% "
       "percentile-bootstrap interval ("
    << c.options.bootstrap.resamples << " resamples, seed " << c.options.bootstrap.seed
    << "), exact two-sided sign test.</p>\n<table><thead><tr><th>runs</th><th>paired</th>";
  for (const std::string& col : c.columns)
    h << "<th>" << column_abbreviation(col, c.mode) << "</th>";
  h << "<th>wins/losses/ties</th></tr></thead><tbody>\n";
  for (const PairedComparison& p : c.pairs) {
    h << "<tr><td>" << html_escape(c.runs[p.other].label + " − " + c.runs[p.base].label)
      << "</td><td>" << p.paired << "</td>";
    for (std::size_t k = 0; k < c.columns.size(); ++k) {
      h << "<td>" << fixed_decimals(100 * p.mean_difference[k], 2, true) << "<br><small>["
        << fixed_decimals(100 * p.interval[k].low, 2, true) << ", "
        << fixed_decimals(100 * p.interval[k].high, 2, true) << "] p="
        << (p.p_value[k] < 1e-4 ? std::string("&lt;0.0001") : fixed_decimals(p.p_value[k], 4))
        << "</small></td>";
    }
    const WinsLossesTies& w = p.wins.back();
    h << "<td>" << w.wins << "/" << w.losses << "/" << w.ties << "</td></tr>\n";
  }
  h << "</tbody></table>\n";
}

void distributions_section(std::ostringstream& h, const eval::RunFolder& run,
                           const std::vector<std::string>& columns) {
  h << "<h2>Sub-score distributions</h2>\n<div class=\"row\">\n";
  for (const std::string& col : columns) {
    const std::size_t c = run.column_index(col);
    std::vector<double> values;
    for (const eval::RunRow& row : run.rows) {
      if (row.valid) values.push_back(row.values[c]);
    }
    h << histogram_svg(values, column_abbreviation(col, run.mode)) << "\n";
  }
  h << "</div>\n";
}

void groups_section(std::ostringstream& h, const eval::RunFolder& run, const SceneGroups& groups,
                    const std::string& note) {
  h << "<h2>Score by map and driving command</h2>\n";
  if (groups.tokens.empty()) {
    h << "<p>No breakdown: " << html_escape(note) << "</p>\n";
    return;
  }
  const std::size_t score = run.column_index("score");
  std::map<std::string, std::pair<double, std::size_t>> by_map, by_command;
  for (const eval::RunRow& row : run.rows) {
    const std::size_t g = groups.find(row.token);
    if (!row.valid || g == std::string::npos) continue;
    by_map[groups.map_names[g]].first += row.values[score];
    ++by_map[groups.map_names[g]].second;
    by_command[groups.commands[g]].first += row.values[score];
    ++by_command[groups.commands[g]].second;
  }
  const std::string name = column_abbreviation("score", run.mode);
  h << "<div class=\"row\">\n";
  for (const auto* groups_of : {&by_map, &by_command}) {
    std::vector<std::string> labels;
    std::vector<double> values;
    for (const auto& [key, acc] : *groups_of) {
      labels.push_back(key + " (" + std::to_string(acc.second) + ")");
      values.push_back(acc.first / static_cast<double>(acc.second));
    }
    h << bars_svg(labels, values, name + (groups_of == &by_map ? " by map" : " by command"))
      << "\n";
  }
  h << "</div>\n";
}

void gallery_section(std::ostringstream& h, const eval::RunFolder& run,
                     const ReportOptions& options, std::size_t* shown) {
  h << "<h2>Failure gallery</h2>\n";
  std::vector<std::string> tokens;
  const std::size_t score = run.column_index("score");
  for (const std::string& t : select_worst(run, options.gallery)) {
    if (run.rows[run.row_index(t)].values[score] < 1.0) tokens.push_back(t);
  }
  if (tokens.empty()) {
    h << "<p>No valid scene scores below 1.</p>\n";
    return;
  }
  h << "<p>The " << tokens.size() << " lowest-scoring scenes (re-simulated from the run's plans; "
    << "<code>s2sim replay " << html_escape(run.dir) << " TOKEN</code> makes the same).</p>\n"
    << "<div class=\"row gallery\">\n";
  const RunReplayer replayer(run);
  for (const std::string& token : tokens) {
    const ReplayScene scene = replayer.scene(token);
    const ReplayFiles files = write_replay(scene, (fs::path(options.out_dir) / "replays").string());
    // The thumbnail shows the first infraction if there is one, else the last step.
    const std::string thumb =
        fs::path(files.key_frames.size() > 2 ? files.key_frames[1] : files.key_frames.back())
            .filename()
            .string();
    // A thumbnail (the key frame) that opens the video; tables and pictures need no script.
    const std::string target =
        files.codec == "png" ? thumb : fs::path(files.video).filename().string();
    h << "<figure><a href=\"replays/" << target << "\"><img loading=\"lazy\" src=\"replays/"
      << thumb << "\" alt=\"replay of " << token << "\"></a>";
    h << "<figcaption><code>" << token << "</code> (<a href=\"replays/" << target
      << "\">video</a>, <a href=\"replays/" << thumb << "\">key frame</a>) "
      << html_escape(scene.map_name) << ", " << html_escape(scene.command) << ", "
      << column_abbreviation("score", run.mode) << " "
      << fixed_decimals(run.rows[run.row_index(token)].values[score], 3) << "<ul>";
    for (const auto& [metric, why] : scene.reasons) {
      h << "<li>" << column_abbreviation(metric, run.mode) << ": " << html_escape(why) << "</li>";
    }
    h << "</ul></figcaption></figure>\n";
    ++*shown;
  }
  h << "</div>\n";
}

void scene_table(std::ostringstream& h, const eval::RunFolder& run, const SceneGroups& groups) {
  h << "<h2>Scenes</h2>\n<p>" << run.rows.size()
    << " scenes in split order; click a column to sort.</p>\n<div class=\"scroll\"><table "
       "id=\"scenes\" class=\"sortable\"><thead><tr><th>token</th><th>map</th><th>command</th>";
  for (const std::string& col : run.columns) {
    h << "<th title=\"" << col << "\">" << column_abbreviation(col, run.mode) << "</th>";
  }
  h << "</tr></thead><tbody>\n";
  for (const eval::RunRow& row : run.rows) {
    const std::size_t g = groups.find(row.token);
    h << "<tr class=\"scene" << (row.valid ? "" : " invalid") << "\"><td>" << row.token
      << "</td><td>" << (g == std::string::npos ? "-" : html_escape(groups.map_names[g]))
      << "</td><td>" << (g == std::string::npos ? "-" : groups.commands[g]) << "</td>";
    for (std::size_t c = 0; c < run.columns.size(); ++c) {
      const double v = row.values[c];
      const bool bad = !std::isnan(v) && v < 1.0 && run.columns[c] != "ego_progress" &&
                       run.columns[c] != "score";
      h << "<td data-v=\"" << (std::isnan(v) ? "" : fixed_decimals(v, 6)) << "\""
        << (bad ? " class=\"bad\"" : "") << ">"
        << (row.valid ? fixed_decimals(v, 3) : std::string("invalid")) << "</td>";
    }
    h << "</tr>\n";
  }
  h << "</tbody></table></div>\n";
}

}  // namespace

ReportFiles write_report(const eval::RunFolder& run, const std::vector<eval::RunFolder>& others,
                         const ReportOptions& options) {
  std::vector<eval::RunFolder> runs = {run};
  runs.insert(runs.end(), others.begin(), others.end());
  CompareOptions compare = options.compare;
  std::string note;
  const SceneGroups groups = read_scene_groups(run, &note);
  Comparison comparison;
  if (runs.size() > 1) {
    comparison = compare_runs(runs, groups, compare);
  } else {
    // A report of one run: its own summary row, no pairs.
    comparison.mode = run.mode;
    comparison.columns = table_columns(run.mode);
    RunSummary s{compare.labels.empty() ? run.policy_name : compare.labels.front(),
                 run.dir,
                 run.rows.size(),
                 0,
                 {}};
    for (const eval::RunRow& row : run.rows) s.valid += row.valid ? 1 : 0;
    for (const std::string& col : comparison.columns) {
      const std::size_t c = run.column_index(col);
      std::vector<double> values;
      for (const eval::RunRow& row : run.rows) {
        if (row.valid) values.push_back(row.values[c]);
      }
      s.means.push_back(mean_of_numbers(values));
    }
    comparison.runs.push_back(std::move(s));
  }
  fs::create_directories(options.out_dir);
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
    << "<meta name=\"viewport\" content=\"width=device-width\"><title>s2sim report: "
    << html_escape(run.policy_name) << " on " << html_escape(run.split_name) << "</title><style>"
    << report_assets::kStyle << "</style></head><body>\n";
  h << "<h1>" << html_escape(run.policy_name) << " on " << html_escape(run.split_name) << "</h1>\n"
    << "<div class=\"sub\">scorer <code>" << scoring::scoring_mode_name(run.mode)
    << "</code>, run <code>" << html_escape(run.dir) << "</code>, split hash <code>"
    << html_escape(run.split_hash.substr(0, 16)) << "</code></div>\n";
  summary_section(h, comparison);
  distributions_section(h, run, comparison.columns);
  groups_section(h, run, groups, note);
  ReportFiles files;
  if (options.gallery > 0) gallery_section(h, run, options, &files.gallery);
  scene_table(h, run, groups);
  h << "<h2>Manifest</h2>\n<pre>" << html_escape(read_file(run.manifest_file)) << "</pre>\n";
  h << "<script>" << report_assets::kScript << "</script>\n</body></html>\n";
  files.index = (fs::path(options.out_dir) / "index.html").string();
  files.scene_rows = run.rows.size();
  sim::write_file_atomically(files.index, h.str());
  return files;
}

}  // namespace s2sim::replay
