// `harness fit` and `harness rollout` end to end: files in, files out, and one-line errors with exit 2.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <sstream>

#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

using Catch::Contains;
using test_support::runHarness;

namespace {

// A smooth lift-and-move demo (minimum-jerk profile along a bump), 200 samples over 1 s.
std::string demoCsv(double noise_phase = 0) {
  std::ostringstream out;
  out.precision(12);
  out << "t,x,y,z\n";
  for (int i = 0; i < 200; ++i) {
    const double t = i / 199.0, u = 10 * t * t * t - 15 * t * t * t * t + 6 * t * t * t * t * t;
    out << t << ',' << 0.3 * u << ',' << 0.02 * std::sin(M_PI * u) << ',' << 0.08 * std::sin(M_PI * u) + 1e-5 * std::sin(50 * t + noise_phase)
        << '\n';
  }
  return out.str();
}

std::vector<std::vector<double>> readCsv(const std::string& path, std::string& header) {
  std::ifstream in(path);
  std::getline(in, header);
  std::vector<std::vector<double>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

int lines(const std::string& text) {
  int n = 0;
  for (char c : text) n += c == '\n';
  return n;
}

}  // namespace

TEST_CASE("fit then rollout reproduces the demo and honours a new goal") {
  test_support::TempDir dir;
  const auto demo = dir.write("demo.csv", demoCsv());
  const auto skill = dir.file("skill.json"), traj = dir.file("traj.csv"), moved = dir.file("moved.csv");
  const auto fit = runHarness("fit '" + demo + "' --out '" + skill + "' --method ceres --basis 30");
  INFO(fit.output);
  REQUIRE(fit.exit_code == 0);
  CHECK_THAT(fit.output, Contains("rmse"));
  const auto valid = runHarness("validate '" + skill + "'");
  CHECK(valid.exit_code == 0);
  // With the demo's sample interval the rollout lands on the demo's sample times.
  const auto roll = runHarness("rollout '" + skill + "' --out '" + traj + "' --dt 0.0050251256281407036");
  INFO(roll.output);
  REQUIRE(roll.exit_code == 0);
  std::string header, demo_header;
  const auto rows = readCsv(traj, header);
  const auto demo_rows = readCsv(demo, demo_header);
  CHECK(header == "t,x,y,z,vx,vy,vz");
  REQUIRE(rows.size() == demo_rows.size());
  double worst = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    REQUIRE(rows[i][0] == Approx(demo_rows[i][0]).margin(1e-9));
    worst = std::max(worst, std::hypot(rows[i][1] - demo_rows[i][1], rows[i][2] - demo_rows[i][2], rows[i][3] - demo_rows[i][3]));
  }
  INFO("worst reproduction error " << worst << " m");
  CHECK(worst < 1e-3);
  const auto moved_run = runHarness("rollout '" + skill + "' --out '" + moved + "' --start 1,1,0 --goal 1,1.6,0 --scale 1,2 --tau 2");
  REQUIRE(moved_run.exit_code == 0);
  const auto moved_rows = readCsv(moved, header);
  CHECK(moved_rows.back()[0] == Approx(2.0));
  CHECK(std::abs(moved_rows.back()[2] - 1.6) < 4e-3);
  double peak_z = 0;
  for (const auto& r : moved_rows) peak_z = std::max(peak_z, r[3]);
  CHECK(peak_z == Approx(2 * 2 * 0.08).epsilon(0.05));  // s_g = 2, c = 2 on an 8 cm bump
}

TEST_CASE("fit and rollout report bad input on one line with exit code 2") {
  test_support::TempDir dir;
  const auto demo = dir.write("demo.csv", demoCsv());
  const auto skill = dir.file("skill.json");
  REQUIRE(runHarness("fit '" + demo + "' --out '" + skill + "' --method lwr").exit_code == 0);
  const auto nan_demo = dir.write("nan.csv", "t,x\n0,0\n0.5,nan\n1,1\n");
  const auto flat = dir.write("short.csv", "t,x,y,z\n0,0,0,0\n1,1,1,1\n");
  const auto two_d = dir.write("xy.csv", "t,x,y\n0,0,0\n0.5,0.1,0.1\n1,0.2,0.2\n");
  const std::pair<std::string, std::string> cases[] = {
      {"fit '" + nan_demo + "' --out '" + dir.file("o.json") + "'", "nan.csv:3"},
      {"fit '" + flat + "' --out '" + dir.file("o.json") + "'", "at least 3 samples"},
      {"fit '" + demo + "' '" + two_d + "' --out '" + dir.file("o.json") + "'", "xy.csv"},
      {"fit '" + demo + "' --out '" + dir.file("o.json") + "' --basis 1", "--basis"},
      {"fit '" + dir.file("missing.csv") + "' --out '" + dir.file("o.json") + "'", "missing.csv"},
      {"rollout '" + skill + "' --out '" + dir.file("t.csv") + "' --start 1,2", "--start"},
      {"rollout '" + skill + "' --out '" + dir.file("t.csv") + "' --goal 1,x,2", "--goal"},
      {"rollout '" + skill + "' --out '" + dir.file("t.csv") + "' --scale 1,2,3", "--scale"},
      {"rollout '" + skill + "' --out '" + dir.file("t.csv") + "' --dt 0.5", "stability"},
      {"rollout '" + skill + "' --out '" + dir.file("t.csv") + "' --tau -1", "--tau"},
      {"rollout '" + skill + "' --out '" + dir.file("t.csv") + "' --variant rotation --scale 1,2", "modified"},
      {"rollout '" + demo + "' --out '" + dir.file("t.csv") + "'", "demo.csv"},
  };
  for (const auto& [args, expected] : cases) {
    const auto result = runHarness(args);
    INFO(args << "\n" << result.output);
    CHECK(result.exit_code == 2);
    CHECK_THAT(result.output, Contains(expected));
    CHECK(lines(result.output) == 1);
  }
}

TEST_CASE("rollout with start equal to goal warns and succeeds") {
  test_support::TempDir dir;
  const auto demo = dir.write("demo.csv", demoCsv());
  const auto skill = dir.file("skill.json");
  REQUIRE(runHarness("fit '" + demo + "' --out '" + skill + "' --method lwr --variant rotation").exit_code == 0);
  const auto result = runHarness("rollout '" + skill + "' --out '" + dir.file("t.csv") + "' --start 0,0,0 --goal 0,0,0");
  INFO(result.output);
  CHECK(result.exit_code == 0);
  CHECK_THAT(result.output, Contains("warning") && Contains("start == goal"));
}
