// dmp_make_demos OUT_DIR [SEED]: writes the synthetic demonstrations of experiments/demos/.
//
// The demos are SYNTHETIC, not recorded from a person. Each is a minimum-jerk path through via points
// (dmp::minimumJerk) made to look like kinesthetic teaching:
//   * variability between demos: duration +-10 %, via points jittered by 3 mm (end points by 1 mm);
//   * speed variation within a demo: time warp u -> u + a sin(2 pi u) / (2 pi), |a| <= 0.3 (monotone,
//     keeps rest at both ends);
//   * sensor noise: white, 0.15 mm per axis; physiological tremor: 8-12 Hz, 0.1 mm amplitude per axis;
//   * sampling at 200 Hz with +-0.5 ms timestamp jitter (non-uniform, as a logger would record).
// Units: metres, seconds; world frame z up, matching worlds/peg_ring.json (ring at x = 0.5, y = 0).
// Every random draw comes from one common::Random seeded by SEED (default 7): same seed, same files, on any
// standard library.
#include <Eigen/Core>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "common/atomic_file.hpp"
#include "common/random.hpp"
#include "dmp/min_jerk.hpp"

namespace {

struct SkillShape {
  std::string name;
  double duration_s;
  std::vector<double> knot_fraction;  // via point times as fractions of the duration
  Eigen::MatrixXd knots;              // 3 x K via points
  int demos;
};

std::vector<SkillShape> shapes() {
  std::vector<SkillShape> out;
  {  // approach/transfer: lift, move, lower (a pick-and-place arc), 25 cm sideways and 8 cm up
    Eigen::MatrixXd k(3, 5);
    k << 0.30, 0.31, 0.40, 0.49, 0.50,  //
        -0.20, -0.19, -0.10, -0.01, 0.00,  //
        0.15, 0.21, 0.23, 0.21, 0.15;
    out.push_back({"transfer_arc", 2.0, {0.0, 0.2, 0.5, 0.8, 1.0}, k, 3});
  }
  {  // vertical insertion: straight down 5.5 cm, slowing for the last centimetre
    Eigen::MatrixXd k(3, 3);
    k << 0.50, 0.50, 0.50,  //
        0.00, 0.00, 0.00,  //
        0.150, 0.105, 0.095;
    out.push_back({"insert", 1.5, {0.0, 0.45, 1.0}, k, 2});
  }
  {  // retreat: straight up 5.5 cm
    Eigen::MatrixXd k(3, 2);
    k << 0.50, 0.50,  //
        0.00, 0.00,  //
        0.095, 0.150;
    out.push_back({"retreat", 1.0, {0.0, 1.0}, k, 2});
  }
  {  // wiping stroke: 30 cm along the table at constant height, a slight bow, near-constant speed
    Eigen::MatrixXd k(3, 5);
    k << 0.35, 0.352, 0.355, 0.352, 0.35,  //
        -0.15, -0.08, 0.00, 0.08, 0.15,  //
        0.05, 0.05, 0.05, 0.05, 0.05;
    out.push_back({"wipe_stroke", 2.0, {0.0, 0.2, 0.5, 0.8, 1.0}, k, 3});
  }
  return out;
}

void writeDemo(const std::string& path, const Eigen::VectorXd& t, const Eigen::MatrixXd& x) {
  std::string out = "t,x,y,z\n";
  for (Eigen::Index i = 0; i < t.size(); ++i) {
    char line[128];
    std::snprintf(line, sizeof line, "%.6f,%.6f,%.6f,%.6f\n", t(i), x(0, i), x(1, i), x(2, i));
    out += line;
  }
  common::writeFileAtomic(path, out);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::cerr << "usage: dmp_make_demos OUT_DIR [SEED]\n";
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  common::Random rng(argc == 3 ? std::stoull(argv[2]) : 7);
  std::filesystem::create_directories(dir);
  const auto unit = [&rng] { return rng.uniform(-1.0, 1.0); };
  const auto gauss = [&rng] { return rng.normal(); };
  for (const SkillShape& shape : shapes()) {
    for (int demo = 1; demo <= shape.demos; ++demo) {
      const double duration = shape.duration_s * (1.0 + 0.1 * unit());
      Eigen::MatrixXd knots = shape.knots;
      for (Eigen::Index j = 0; j < knots.cols(); ++j) {
        const bool end = j == 0 || j + 1 == knots.cols();
        for (Eigen::Index r = 0; r < 3; ++r) knots(r, j) += (end ? 0.001 : 0.003) * gauss();
      }
      Eigen::VectorXd knot_t(knots.cols());
      for (Eigen::Index j = 0; j < knots.cols(); ++j) knot_t(j) = shape.knot_fraction[j] * duration;
      const double warp = 0.3 * unit();
      const double tremor_hz = 8.0 + 4.0 * (0.5 + 0.5 * unit());
      Eigen::Vector3d tremor_phase;
      for (int r = 0; r < 3; ++r) tremor_phase(r) = M_PI * unit();
      const int samples = static_cast<int>(std::lround(duration * 200.0)) + 1;
      Eigen::VectorXd t(samples), warped(samples);
      for (int i = 0; i < samples; ++i) {
        const double nominal = duration * i / (samples - 1);
        const bool end = i == 0 || i + 1 == samples;
        t(i) = end ? nominal : nominal + 0.0005 * unit();
        const double u = t(i) / duration;
        warped(i) = duration * (u + warp * std::sin(2 * M_PI * u) / (2 * M_PI));
      }
      Eigen::MatrixXd x = dmp::minimumJerk(knot_t, knots, warped);
      for (int i = 0; i < samples; ++i)
        for (int r = 0; r < 3; ++r)
          x(r, i) += 0.00015 * gauss() + 0.0001 * std::sin(2 * M_PI * tremor_hz * t(i) + tremor_phase(r));
      const auto path = dir / (shape.name + "_" + std::to_string(demo) + ".csv");
      writeDemo(path.string(), t, x);
      std::cout << path.string() << ": " << samples << " samples, " << duration << " s\n";
    }
  }
  return 0;
}
