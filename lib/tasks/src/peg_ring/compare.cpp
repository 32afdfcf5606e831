#include <cmath>
#include <iomanip>
#include <sstream>

#include "tasks/peg_ring/report.hpp"
#include "tasks/stats.hpp"

namespace tasks::peg_ring {
namespace {

using common::Json;

std::vector<double> finiteValues(const Json& arr) {
  std::vector<double> v;
  for (const auto& x : arr)
    if (x.is_number()) v.push_back(x.get<double>());
  return v;
}

std::string fmt(double v, int precision = 2) {
  if (!std::isfinite(v)) return "–";
  std::ostringstream s;
  s << std::fixed << std::setprecision(precision) << v;
  return s.str();
}

std::string meanCell(const Json& t, std::size_t k) {
  if (k >= t.at("mean_attempts").size() || t.at("mean_attempts")[k].is_null()) return "–";
  const Json& ci = t.at("ci95").at(k);  // .at(): a summary from a file may be of any shape
  std::string s = fmt(t.at("mean_attempts")[k].get<double>());
  if (!ci.at(0).is_null()) s += " ± " + fmt((ci.at(1).get<double>() - ci.at(0).get<double>()) / 2);
  return s;
}

const Json* matchGroup(const Json& reference_groups, const Json& group) {
  for (const auto& g : reference_groups)
    if (g.at("name") == group.at("name")) return &g;
  return reference_groups.empty() ? nullptr : &reference_groups[0];
}

}  // namespace

std::string compareMarkdown(const std::vector<std::string>& dirs, const std::vector<Json>& summaries) {
  std::ostringstream out;
  const Json& ref_groups = summaries.at(0).at("groups");
  struct Column {
    std::string label;
    const Json* group;
    const Json* reference;  // null for the reference directory's own columns
  };
  std::vector<Column> cols;
  for (std::size_t d = 0; d < summaries.size(); ++d)
    for (const auto& g : summaries[d].at("groups")) {
      const std::string label = dirs[d] + ":" + g.at("name").get<std::string>();
      cols.push_back({label, &g, d == 0 ? nullptr : matchGroup(ref_groups, g)});
    }
  out << "Mean attempts (± 95% CI across seeds); Δ = column − its match in " << dirs[0]
      << " (Welch 95% CI; * = interval excludes 0)\n\n| insertions |";
  for (const auto& c : cols) {
    out << ' ' << c.label << " |";
    if (c.reference) out << " Δ |";
  }
  out << "\n|---|";
  for (const auto& c : cols) out << (c.reference ? "---|---|" : "---|");
  out << '\n';
  if (cols.empty()) return out.str();
  const Json& cps = cols[0].group->at("table").at("checkpoints");
  for (std::size_t k = 0; k < cps.size(); ++k) {
    out << "| " << cps[k] << " |";
    for (const auto& c : cols) {
      const Json& t = c.group->at("table");
      out << ' ' << meanCell(t, k) << " |";
      if (!c.reference) continue;
      const Json& rt = c.reference->at("table");
      if (k >= t.at("per_seed").size() || k >= rt.at("per_seed").size()) {
        out << " – |";
        continue;
      }
      const auto d = differenceInterval(finiteValues(t.at("per_seed")[k]), finiteValues(rt.at("per_seed")[k]));
      out << ' ' << (d.mean >= 0 ? "+" : "") << fmt(d.mean);
      if (std::isfinite(d.lo)) out << " [" << fmt(d.lo) << ", " << fmt(d.hi) << "]" << (d.lo > 0 || d.hi < 0 ? "*" : "");
      out << " |";
    }
    out << '\n';
  }
  out << "\n| column | success rate | detection accuracy | errors |\n|---|---|---|---|\n";
  for (const auto& c : cols) {
    const Json& g = *c.group;
    const Json& acc = g.at("detection").at("accuracy");
    out << "| " << c.label << " | " << (g.at("success_rate").is_null() ? "–" : fmt(g.at("success_rate").get<double>(), 3))
        << " | " << (acc.is_null() ? "–" : fmt(acc.get<double>(), 3)) << " | " << g.at("errors") << " |\n";
  }
  return out.str();
}

}  // namespace tasks::peg_ring
