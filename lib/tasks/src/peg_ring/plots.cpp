// `harness plot` of a peg-ring result: gnuplot PNGs under DIR/plots/ (see report.hpp).
#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/atomic_file.hpp"
#include "common/json_file.hpp"
#include "common/path_probe.hpp"
#include "tasks/gnuplot.hpp"
#include "tasks/peg_ring/paper_reference.hpp"
#include "tasks/peg_ring/record_json.hpp"
#include "tasks/peg_ring/report.hpp"

namespace tasks::peg_ring {
namespace {

namespace fs = std::filesystem;
using common::Json;

std::string quoted(const fs::path& p) { return gnuplotString(p.string()); }

// Plain text everywhere: group names such as bls_rr must not turn into subscripts.
constexpr const char* kTerminal = "set terminal pngcairo noenhanced";

void writeText(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw common::OutputError(path.string(), "cannot write", errno);
}

// Run logs of the directory grouped in summary order.
std::vector<std::vector<tasks::peg_ring::RunLog>> readGroups(const fs::path& dir, const Json& summary) {
  std::vector<std::vector<tasks::peg_ring::RunLog>> groups(summary.at("groups").size());
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const Json& group = summary.at("groups")[g];
    for (const auto& seed : group.at("seeds")) {
      const fs::path log =
          dir / "runs" / (tasks::peg_ring::runId(group.at("name").get<std::string>(), seed.get<std::uint64_t>()) + ".jsonl");
      if (common::textFileExists(log.string())) groups[g].push_back(tasks::peg_ring::readRunLog(log.string()));
    }
  }
  return groups;
}

std::string learningCurve(const fs::path& plots, const Json& summary) {
  std::ostringstream plot;
  plot << kTerminal << " size 900,560 font ',10'\nset output " << quoted(plots / "learning_curve.png") << "\n"
       << "set title 'Attempts to a successful insertion (mean, 95% CI across seeds)'\n"
       << "set xlabel 'insertions so far'\nset ylabel 'attempts'\nset key top right\nset grid\nset yrange [0:*]\n"
       << "set style fill transparent solid 0.2 noborder\nplot ";
  const Json& groups = summary.at("groups");
  for (std::size_t g = 0; g < groups.size(); ++g) {
    std::ostringstream data;
    const Json& curve = groups[g].at("curve");
    for (std::size_t i = 0; i < curve.at("mean_attempts").size(); ++i) {
      const Json& m = curve.at("mean_attempts")[i];
      const Json& ci = curve.at("ci95").at(i);  // .at(): a summary from a file may be of any shape
      if (m.is_null()) continue;
      const double lo = ci.at(0).is_null() ? m.get<double>() : ci.at(0).get<double>();
      const double hi = ci.at(1).is_null() ? m.get<double>() : ci.at(1).get<double>();
      data << i << ' ' << m.get<double>() << ' ' << lo << ' ' << hi << '\n';
    }
    const fs::path file = plots / ("curve_" + std::to_string(g) + ".dat");
    writeText(file, data.str());
    const std::string name = groups[g].at("name").get<std::string>();
    plot << quoted(file) << " using 1:3:4 with filledcurves lc " << g + 1 << " notitle, " << quoted(file)
         << " using 1:2 with lines lw 2 lc " << g + 1 << " title " << gnuplotString(name) << ", ";
  }
  std::ostringstream paper;
  for (std::size_t i = 0; i < tasks::peg_ring::kPaperCheckpoints.size(); ++i)
    paper << tasks::peg_ring::kPaperCheckpoints[i] << ' ' << tasks::peg_ring::kPaperMeanAttempts[i] << '\n';
  writeText(plots / "paper_table2.dat", paper.str());
  plot << quoted(plots / "paper_table2.dat")
       << " using 1:2 with linespoints pt 7 ps 1.2 lc rgb 'black' dt 2 title 'paper Table II'\n";
  return plot.str();
}

// Every seed's own curve (attempts averaged over a sliding window of the table's width), one colour per group:
// a mean across seeds can hide seeds that diverge while the others converge.
std::string perSeedCurves(const fs::path& plots, const Json& summary,
                          const std::vector<std::vector<tasks::peg_ring::RunLog>>& groups) {
  std::ostringstream plot;
  plot << kTerminal << " size 900,560 font ',10'\nset output " << quoted(plots / "per_seed.png") << "\n"
       << "set title 'Attempts per seed (sliding mean over the table window)'\n"
       << "set xlabel 'insertions so far'\nset ylabel 'attempts'\nset key top right\nset grid\nset yrange [0:*]\nplot ";
  bool any = false;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const int window = summary.at("groups")[g].at("table").value("window", 5);
    std::ostringstream data;
    for (const auto& run : groups[g]) {
      for (std::size_t i = 0; i + static_cast<std::size_t>(window) <= run.trials.size(); ++i) {
        double sum = 0;
        for (int k = 0; k < window; ++k) sum += run.trials[i + static_cast<std::size_t>(k)].attempts;
        data << run.trials[i].insertion << ' ' << sum / window << '\n';
      }
      data << "\n\n";
    }
    if (groups[g].empty()) continue;
    const fs::path file = plots / ("per_seed_" + std::to_string(g) + ".dat");
    writeText(file, data.str());
    const std::string name = summary.at("groups")[g].at("name").get<std::string>();
    for (std::size_t r = 0; r < groups[g].size(); ++r) {
      plot << (any ? ", " : "") << quoted(file) << " index " << r << " using 1:2 with lines lw 1 lc " << g + 1
           << (r == 0 ? " title " + gnuplotString(name) : std::string(" notitle"));
      any = true;
    }
  }
  if (!any) plot << "0 notitle lc rgb 'white'";
  plot << "\n";
  return plot.str();
}

std::string circle(double r_m) {
  std::ostringstream s;
  s << "set object 1 circle at 0,0 size " << r_m * 1e3 << " fc rgb '#2ca02c' fs transparent solid 0.25 noborder\n";
  return s.str();
}

std::string initialOffsets(const fs::path& plots, const std::vector<std::vector<tasks::peg_ring::RunLog>>& groups) {
  std::ostringstream starts, probes;
  for (const auto& g : groups)
    for (const auto& run : g) {
      for (const auto& c : run.header.calibration) probes << c.point_m.x() * 1e3 << ' ' << c.point_m.y() * 1e3 << '\n';
      for (const auto& t : run.trials) {
        const Eigen::Vector2d d = (t.start_point_m - t.ring_center_m) * 1e3;
        starts << d.x() << ' ' << d.y() << '\n';
      }
    }
  writeText(plots / "starts.dat", starts.str());
  writeText(plots / "probes.dat", probes.str());
  std::ostringstream plot;
  plot << kTerminal << " size 640,640 font ',10'\nset output " << quoted(plots / "initial_offsets.png") << "\n"
       << "set title 'Initial insertion points (red) and calibration probes (blue), relative to the true centre'\n"
       << "set xlabel 'x (mm)'\nset ylabel 'y (mm)'\nset size ratio -1\nset grid\nset xrange [-6:6]\nset yrange [-6:6]\n"
       << circle(1e-3) << "plot " << quoted(plots / "starts.dat") << " using 1:2 with points pt 7 ps 0.5 lc rgb 'red' title 'start points', "
       << quoted(plots / "probes.dat") << " using 1:2 with points pt 7 ps 1.5 lc rgb 'blue' title 'calibration probes'\n";
  return plot.str();
}

std::string attemptPaths(const fs::path& plots, const std::vector<std::vector<tasks::peg_ring::RunLog>>& groups) {
  // The first few multi-attempt trials of the first run: the paper's Fig. 11 (s -> a -> b -> f).
  std::ostringstream data;
  int shown = 0;
  if (!groups.empty() && !groups[0].empty())
    for (const auto& t : groups[0][0].trials) {
      if (t.attempt_log.size() < 2 || t.attempt_log.size() > 8 || !t.success) continue;
      for (const auto& a : t.attempt_log) {
        const Eigen::Vector2d d = (a.point_m - a.ring_center_m) * 1e3;
        data << d.x() << ' ' << d.y() << ' ' << t.insertion << '\n';
      }
      data << "\n\n";
      if (++shown == 4) break;
    }
  writeText(plots / "paths.dat", data.str());
  std::ostringstream plot;
  plot << kTerminal << " size 640,640 font ',10'\nset output " << quoted(plots / "attempt_paths.png") << "\n"
       << "set title 'Attempt paths of successful trials, relative to the true centre (green: clearance)'\n"
       << "set xlabel 'x (mm)'\nset ylabel 'y (mm)'\nset size ratio -1\nset grid\nset xrange [-6:6]\nset yrange [-6:6]\n"
       << circle(1e-3);
  if (shown == 0) {
    plot << "set label 1 'no multi-attempt trial to show' at 0,3 center\nplot 0 notitle lc rgb 'white'\n";
  } else {
    plot << "plot for [i=0:" << shown - 1 << "] " << quoted(plots / "paths.dat")
         << " index i using 1:2 with linespoints pt 7 lw 1.5 title sprintf('trial %d', i+1)\n";
  }
  return plot.str();
}

}  // namespace

std::vector<std::string> plotResult(const std::string& dir, const Json& summary) {
  const fs::path plots = fs::path(dir) / "plots";
  const bool existed = common::pathExists(plots.string());
  common::makeFolders(plots.string());
  try {
    const auto groups = readGroups(dir, summary);
    const std::string script = learningCurve(plots, summary) + perSeedCurves(plots, summary, groups) +
                               initialOffsets(plots, groups) + attemptPaths(plots, groups);
    writeText(plots / "plots.gp", script);
    runGnuplot((plots / "plots.gp").string());
  } catch (...) {
    std::error_code ignored;  // a summary that cannot be plotted leaves no half-made plots/ behind
    if (!existed) fs::remove_all(plots, ignored);
    throw;
  }
  return {(plots / "learning_curve.png").string(), (plots / "per_seed.png").string(),
          (plots / "initial_offsets.png").string(),
          (plots / "attempt_paths.png").string()};
}

}  // namespace tasks::peg_ring
