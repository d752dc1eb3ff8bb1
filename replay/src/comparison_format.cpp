#include <cmath>
#include <cstdio>
#include <sstream>

#include <s2sim/replay/run_comparison.h>

#include "number_text.h"

namespace s2sim::replay {
namespace {

std::string percent(double v) {
  return fixed_decimals(100.0 * v, 1);
}
std::string delta(double v) {
  return fixed_decimals(100.0 * v, 2, true);
}
std::string interval(const ConfidenceInterval& ci) {
  return "[" + delta(ci.low) + ", " + delta(ci.high) + "]";
}
std::string p_value(double p) {
  if (std::isnan(p)) return "-";
  if (p < 1e-4) return "<0.0001";
  return fixed_decimals(p, 4);
}
std::string wlt(const WinsLossesTies& w) {
  return std::to_string(w.wins) + "/" + std::to_string(w.losses) + "/" + std::to_string(w.ties);
}
std::string pair_name(const Comparison& c, const PairedComparison& p) {
  return c.runs[p.other].label + " − " + c.runs[p.base].label;
}

std::string markdown_row(const std::vector<std::string>& cells) {
  std::string s = "|";
  for (const std::string& c : cells) s += " " + c + " |";
  return s + "\n";
}
std::string markdown_rule(std::size_t left, std::size_t right) {
  std::string s = "|";
  for (std::size_t i = 0; i < left; ++i) s += "---|";
  for (std::size_t i = 0; i < right; ++i) s += "---:|";
  return s + "\n";
}

std::string score_name(const Comparison& c) {
  return column_abbreviation("score", c.mode);
}

void markdown_groups(std::ostringstream& out, const Comparison& c, const PairedComparison& p,
                     const std::vector<GroupComparison>& groups, const std::string& what) {
  out << "\n**" << score_name(c) << " by " << what << "**, " << pair_name(c, p)
      << " (paired scenes):\n\n";
  out << markdown_row(
      {what, "scenes", c.runs[p.base].label, c.runs[p.other].label, "Δ", "wins/losses/ties"});
  out << markdown_rule(1, 5);
  for (const GroupComparison& g : groups) {
    out << markdown_row({g.key, std::to_string(g.paired), percent(g.base_score),
                         percent(g.other_score), delta(g.other_score - g.base_score), wlt(g.wins)});
  }
}

void markdown_losses(std::ostringstream& out, const Comparison& c, const PairedComparison& p) {
  out << "\n**Largest " << score_name(c) << " losses**, " << pair_name(c, p) << ":\n\n";
  if (p.largest_losses.empty()) {
    out << "none: " << c.runs[p.other].label << " scores no scene lower.\n";
    return;
  }
  out << markdown_row(
      {"token", "map", "command", c.runs[p.base].label, c.runs[p.other].label, "Δ", "replay"});
  out << "|---|---|---|---:|---:|---:|---|\n";
  for (const SceneLoss& l : p.largest_losses) {
    out << markdown_row({"`" + l.token + "`", l.map_name.empty() ? "-" : l.map_name,
                         l.command.empty() ? "-" : l.command, percent(l.base_score),
                         percent(l.other_score), delta(l.other_score - l.base_score),
                         "`s2sim replay " + c.runs[p.other].dir + " " + l.token + "`"});
  }
}

std::string markdown(const Comparison& c) {
  std::ostringstream out;
  out << "Split `" << c.split << "`, scorer `" << scoring::scoring_mode_name(c.mode)
      << "`; scores in percent.\n\n";
  std::vector<std::string> header = {"run", "scenes", "valid"};
  for (const std::string& col : c.columns) header.push_back(column_abbreviation(col, c.mode));
  out << markdown_row(header) << markdown_rule(1, header.size() - 1);
  for (const RunSummary& r : c.runs) {
    std::vector<std::string> row = {r.label, std::to_string(r.scenes), std::to_string(r.valid)};
    for (const double m : r.means) row.push_back(percent(m));
    out << markdown_row(row);
  }
  const BootstrapOptions& b = c.options.bootstrap;
  out << "\nPaired differences (percentage points) over the scenes valid in both runs, with "
      << "95% percentile-bootstrap intervals (" << b.resamples << " resamples, seed " << b.seed
      << ") and exact two-sided sign-test p-values:\n\n";
  header = {"runs", "paired", ""};
  for (const std::string& col : c.columns) header.push_back(column_abbreviation(col, c.mode));
  header.push_back(score_name(c) + " wins/losses/ties");
  out << markdown_row(header) << markdown_rule(3, header.size() - 3);
  for (const PairedComparison& p : c.pairs) {
    std::vector<std::string> d = {pair_name(c, p), std::to_string(p.paired), "Δ"};
    std::vector<std::string> ci = {"", "", "95% CI"};
    std::vector<std::string> pv = {"", "", "p"};
    for (std::size_t k = 0; k < c.columns.size(); ++k) {
      d.push_back(delta(p.mean_difference[k]));
      ci.push_back(interval(p.interval[k]));
      pv.push_back(p_value(p.p_value[k]));
    }
    d.push_back(wlt(p.wins.back()));
    ci.push_back("");
    pv.push_back("");
    out << markdown_row(d) << markdown_row(ci) << markdown_row(pv);
    if (p.not_paired > 0) {
      out << markdown_row({"", "", "not paired", std::to_string(p.not_paired) + " scenes"});
    }
  }
  for (const PairedComparison& p : c.pairs) {
    if (!c.groups_note.empty()) continue;
    markdown_groups(out, c, p, p.by_map, "map");
    markdown_groups(out, c, p, p.by_command, "command");
  }
  if (!c.groups_note.empty()) out << "\nNo breakdown by map and command: " << c.groups_note << "\n";
  // --worst 0 asks for no list, which is not the same as "no scene lower".
  if (c.options.worst > 0) {
    for (const PairedComparison& p : c.pairs) markdown_losses(out, c, p);
  }
  return out.str();
}

std::string latex_escape(const std::string& s) {
  std::string out;
  for (const char ch : s) {
    if (ch == '_' || ch == '&' || ch == '%' || ch == '#' || ch == '$') out += '\\';
    out += ch;
  }
  return out;
}

// Table I (one row per run) and Table II style difference rows, for a paper (booktabs).
std::string latex(const Comparison& c) {
  std::ostringstream out;
  out << "% s2sim compare: split " << latex_escape(c.split) << ", scorer "
      << scoring::scoring_mode_name(c.mode) << "; differences with 95% bootstrap CI ("
      << c.options.bootstrap.resamples << " resamples, seed " << c.options.bootstrap.seed << ")\n";
  out << "\\begin{tabular}{l" << std::string(c.columns.size(), 'r') << "}\n\\toprule\n";
  out << "Method";
  for (const std::string& col : c.columns) out << " & " << column_abbreviation(col, c.mode);
  out << " \\\\\n\\midrule\n";
  for (const RunSummary& r : c.runs) {
    out << latex_escape(r.label);
    for (const double m : r.means) out << " & " << percent(m);
    out << " \\\\\n";
  }
  out << "\\midrule\n";
  for (const PairedComparison& p : c.pairs) {
    out << "$\\Delta$ " << latex_escape(c.runs[p.other].label) << " vs "
        << latex_escape(c.runs[p.base].label);
    for (std::size_t k = 0; k < c.columns.size(); ++k) {
      out << " & $" << delta(p.mean_difference[k]) << "_{" << delta(p.interval[k].low) << "}^{"
          << delta(p.interval[k].high) << "}$";
    }
    out << " \\\\\n";
  }
  out << "\\bottomrule\n\\end{tabular}\n";
  return out.str();
}

// One long table: every number of the comparison, one per row, for scripts.
std::string csv(const Comparison& c) {
  std::ostringstream out;
  out << "section,group,run,base,column,scenes,value,difference,ci_low,ci_high,p_value,wins,"
         "losses,ties\n";
  auto raw = [](double v) {
    if (std::isnan(v)) return std::string();
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.6f", v);
    return std::string(buf);
  };
  for (const RunSummary& r : c.runs) {
    for (std::size_t k = 0; k < c.columns.size(); ++k) {
      out << "run,all," << r.label << ",," << c.columns[k] << "," << r.valid << ","
          << raw(r.means[k]) << ",,,,,,,\n";
    }
  }
  for (const PairedComparison& p : c.pairs) {
    const std::string names = c.runs[p.other].label + "," + c.runs[p.base].label;
    for (std::size_t k = 0; k < c.columns.size(); ++k) {
      const WinsLossesTies& w = p.wins[k];
      out << "paired,all," << names << "," << c.columns[k] << "," << p.paired << ",,"
          << raw(p.mean_difference[k]) << "," << raw(p.interval[k].low) << ","
          << raw(p.interval[k].high) << "," << raw(p.p_value[k]) << "," << w.wins << "," << w.losses
          << "," << w.ties << "\n";
    }
    auto groups = [&](const std::vector<GroupComparison>& gs, const char* section) {
      for (const GroupComparison& g : gs) {
        out << section << "," << g.key << "," << names << ",score," << g.paired << ","
            << raw(g.other_score) << "," << raw(g.other_score - g.base_score) << ",,,,"
            << g.wins.wins << "," << g.wins.losses << "," << g.wins.ties << "\n";
      }
    };
    groups(p.by_map, "map");
    groups(p.by_command, "command");
    for (const SceneLoss& l : p.largest_losses) {
      out << "loss," << l.token << "," << names << ",score,1," << raw(l.other_score) << ","
          << raw(l.other_score - l.base_score) << ",,,,,,,\n";
    }
  }
  return out.str();
}

}  // namespace

std::string format_comparison(const Comparison& comparison, TableFormat format) {
  switch (format) {
    case TableFormat::kLatex:
      return latex(comparison);
    case TableFormat::kCsv:
      return csv(comparison);
    case TableFormat::kMarkdown:
      break;
  }
  return markdown(comparison);
}

}  // namespace s2sim::replay
