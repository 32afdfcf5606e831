// The information the settled wrench of a landed flat peg carries about where the hole is: from a
// `harness probe --grid` style sample of 200 landings at 1.4–5 mm, a cubic least-squares fit of the offset's
// distance on the centre-of-pressure distance (torque at the end face over the normal force: wrench
// and tool length only) must predict held-out distances within 0.3 mm RMSE, and the centre of
// pressure's direction must give the offset's direction within 5°. With the crowned end (one contact
// point at the hole edge nearest the axis) the same fit is worse than predicting the mean.
#include <catch2/catch.hpp>
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <vector>

#include "sim/probe.hpp"
#include "sim_test_support.hpp"

namespace {

using sim_test::kPi;


struct Landing {
  double distance_m, angle_rad;  ///< truth (evaluation only)
  Eigen::Vector2d cop_m;         ///< from the wrench
  double radial_force, tangential_force, twist;  ///< F_xy along/across the CoP direction, τ_z; over F_z
};

std::vector<Landing> landings(const sim::WorldSpec& spec, int count, std::uint64_t seed) {
  std::vector<Landing> out;
  const double face_z = -spec.tool.length_m;  // sensor frame
  for (const Eigen::Vector2d& offset : sim::probeGrid(0.0014, 0.005, count, seed)) {
    const sim::ProbeResult r = sim::runProbe(spec, 1, offset);
    REQUIRE_FALSE(r.inserted);
    const Eigen::Vector3d f = r.wrench.head<3>(), t = r.wrench.tail<3>();
    const Eigen::Vector2d cop((face_z * f.x() - t.y()) / f.z(), (t.x() + face_z * f.y()) / f.z());
    const Eigen::Vector2d u = cop.normalized();
    out.push_back({offset.norm(), std::atan2(offset.y(), offset.x()), cop, f.head<2>().dot(u) / f.z(),
                   (u.x() * f.y() - u.y() * f.x()) / f.z(), t.z() / f.z()});
  }
  return out;
}

constexpr int kFeatures = 4;
using Features = Eigen::Matrix<double, 1, kFeatures>;

Features features(const Landing& l) {
  const double x = l.cop_m.norm() * 1e3;  // mm: a well-conditioned cubic
  return {1.0, x, x * x, x * x * x};
}

struct Fit {
  double rmse_m, spread_m, max_direction_error_deg, rms_direction_error_deg;
};

/// Fits on the first half, evaluates on the second.
Fit heldOut(const std::vector<Landing>& all) {
  const std::size_t n = all.size() / 2;
  Eigen::MatrixXd X(n, kFeatures);
  Eigen::VectorXd y(n);
  for (std::size_t i = 0; i < n; ++i) {
    X.row(static_cast<Eigen::Index>(i)) = features(all[i]);
    y[static_cast<Eigen::Index>(i)] = all[i].distance_m;
  }
  const Eigen::VectorXd beta = X.colPivHouseholderQr().solve(y);
  double se = 0, mean = 0, var = 0, max_dir = 0, se_dir = 0;
  const std::size_t m = all.size() - n;
  for (std::size_t i = n; i < all.size(); ++i) mean += all[i].distance_m / static_cast<double>(m);
  for (std::size_t i = n; i < all.size(); ++i) {
    const Landing& l = all[i];
    const double e = features(l).dot(beta) - l.distance_m;
    se += e * e;
    var += (l.distance_m - mean) * (l.distance_m - mean);
    const double a = std::atan2(l.cop_m.y(), l.cop_m.x());
    const double da = std::abs(std::remainder(a - l.angle_rad, 2 * kPi)) * 180 / kPi;
    max_dir = std::max(max_dir, da);
    se_dir += da * da;
  }
  const auto md = static_cast<double>(m);
  return {std::sqrt(se / md), std::sqrt(var / md), max_dir, std::sqrt(se_dir / md)};
}

}  // namespace

TEST_CASE("flat peg: the landed wrench tells the hole's distance and direction", "[sim][information]") {
  // The probe at the task's press force: 6 N (K_z 5000 N/m x 1.2 mm). Under the probe's default 30 N
  // the 0.3 kg ring rocks on its feet and the direction scatters by up to 9° (26° with 8 feet; 0.13° for
  // a 30 kg ring): lib/sim/README.md.
  const Fit fit = heldOut(landings(sim_test::pegRing({"probe.press_depth_m=0.0012"}), 200, 2024));
  WARN("flat end, 100 held-out landings at 1.4-5 mm: distance RMSE " << fit.rmse_m * 1e3 << " mm (spread "
       << fit.spread_m * 1e3 << " mm), direction error max " << fit.max_direction_error_deg << " deg, rms "
       << fit.rms_direction_error_deg << " deg");
  CHECK(fit.rmse_m < 0.0003);
  CHECK(fit.max_direction_error_deg < 5.0);
}

TEST_CASE("crowned peg: the landed wrench tells little about the distance", "[sim][information]") {
  // The reason for the flat end: one contact point on the hole edge nearest the axis puts the centre of
  // pressure at ≈ 20 mm − d, but the crown's patch on a piece's straight edge moves it by millimetres.
  const Fit fit = heldOut(landings(sim_test::pegRing({"tool.end_crown_radius_m=0.5"}), 60, 2024));
  WARN("crowned end, 30 held-out landings: distance RMSE " << fit.rmse_m * 1e3 << " mm (spread " << fit.spread_m * 1e3
       << " mm)");
  CHECK(fit.rmse_m > 0.5 * fit.spread_m);
}
