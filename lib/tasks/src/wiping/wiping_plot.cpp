// The paper's Fig. 7 for one run, drawn by gnuplot from the run's CSV files: (a) the pad's path in
// 3-D, (b) the top view with the parts before and after and the end line, (c) the normal force
// during strokes against the set force. Colours as in the paper: skill 1 grey, skill 2 yellow,
// skill 3 blue, human disturbance red.
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "common/atomic_file.hpp"
#include "common/path_probe.hpp"
#include "tasks/gnuplot.hpp"
#include "tasks/wiping/sweep_plan.hpp"
#include "tasks/wiping/run.hpp"

namespace tasks::wiping {
namespace {

namespace fs = std::filesystem;

std::string quoted(const std::string& s) { return gnuplotString(s); }

Eigen::Vector2d point(const common::Json& xy) { return {xy.at(0).get<double>(), xy.at(1).get<double>()}; }

}  // namespace

std::string plotWipingRun(const std::string& out_dir, const std::string& run_id, const common::Json& header,
                          const common::Json& result) {
  const fs::path out(out_dir);
  common::makeFolders((out / "plots").string());
  const std::string path_csv = (out / "runs" / (run_id + "-path.csv")).string();
  const std::string parts_csv = (out / "runs" / (run_id + "-parts.csv")).string();
  const std::string png = (out / "plots" / ("path-" + run_id + ".png")).string();
  const std::string script_path = (out / "plots" / ("path-" + run_id + ".gp")).string();

  CleaningSpec cleaning;
  cleaning.start_m = point(header.at("cleaning_start_m"));
  cleaning.end_m = point(header.at("cleaning_end_m"));
  const double force_set_n = header.at("force_set_n").get<double>();
  const SweepFrame frame = SweepFrame::fromCleaning(cleaning);
  const Eigen::Vector2d a = frame.toWorld({frame.length_m, -0.3}), b = frame.toWorld({frame.length_m, 0.3});
  const Eigen::Vector2d s0 = cleaning.start_m, s1 = cleaning.end_m;
  const std::string title = header.at("group").get<std::string>() + " (seed " + header.at("seed").dump() + "): " +
                            (result.at("success").get<bool>() ? "table clean" : "NOT clean") + ", " +
                            result.at("strokes").dump() + " strokes, " + result.at("recoveries").dump() +
                            " recoveries";

  std::ostringstream gp;
  gp << "set terminal pngcairo size 1650,560 font 'Sans,10'\n"
     << "set output " << quoted(png) << "\n"
     << "set datafile separator ','\n"
     << "col(s, d) = d > 0 ? 0xd62728 : (s == 1 ? 0x8c8c8c : (s == 2 ? 0xe6b000 : (s == 3 ? 0x1f5fbf : 0x2b2b2b)))\n"
     << "set multiplot layout 1,3 title " << quoted(title) << " noenhanced\n"
     << "set key top left\n"
     << "set title '(a) pad path: skill 1 grey, skill 2 yellow, skill 3 blue, disturbance red'\n"
     << "set xlabel 'x (m)'\nset ylabel 'y (m)'\nset zlabel 'z (m)' rotate\nset view 58, 35\nset ticslevel 0\n"
     << "splot " << quoted(path_csv) << " skip 1 using 2:3:4:(col($5,$6)) with lines lc rgb variable lw 2 notitle, "
     << "NaN with lines lc rgb 0x8c8c8c lw 2 title 'skill 1 (transfer)', "
     << "NaN with lines lc rgb 0xe6b000 lw 2 title 'skill 2 (leave / return)', "
     << "NaN with lines lc rgb 0x1f5fbf lw 2 title 'skill 3 (stroke)', "
     << "NaN with lines lc rgb 0xd62728 lw 2 title 'human disturbance'\n"
     << "set title '(b) top view: parts before (open) and after (filled), end line dashed'\n"
     << "set size ratio -1\nset key bottom left\n"
     << "set arrow 1 from " << a.x() << "," << a.y() << " to " << b.x() << "," << b.y() << " nohead dt 2 lc 'black'\n"
     << "set arrow 2 from " << s0.x() << "," << s0.y() << " to " << s1.x() << "," << s1.y()
     << " lw 2 lc rgb 0x4a90d9 filled\n"
     << "plot " << quoted(path_csv) << " skip 1 using 2:3:(col($5,$6)) with lines lc rgb variable lw 1.5 notitle, "
     << quoted(parts_csv) << " skip 1 using 1:2 with points pt 6 ps 1 lc 'dark-gray' title 'parts before', "
     << quoted(parts_csv) << " skip 1 using 4:5 with points pt 7 ps 1 lc 'dark-green' title 'parts after'\n"
     << "unset arrow 1\nunset arrow 2\nset size noratio\n"
     << "set title '(c) normal force on the pad during strokes (true contact force)'\n"
     << "set xlabel 't (s)'\nset ylabel 'F_n (N)'\nset key top right\nset yrange [0:" << 2.5 * force_set_n
     << "]\n"
     << "plot " << quoted(path_csv) << " skip 1 using 1:($5 == 3 ? $7 : NaN) with lines lc rgb 0x1f5fbf title 'F_n (skill 3)', "
     << force_set_n << " with lines dt 2 lc 'black' title 'set force', "
     << quoted(path_csv) << " skip 1 using 1:($6 > 0 ? " << 2.4 * force_set_n
     << " : NaN) with lines lw 6 lc rgb 0xd62728 title 'disturbance'\n"
     << "unset multiplot\n";
  common::writeFileAtomic(script_path, gp.str());
  runGnuplot(script_path);
  return png;
}

}  // namespace tasks::wiping
