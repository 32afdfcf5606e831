// The flat peg end against the quasi-static model of a flat peg on the ring (lib/sim/README.md): pressed
// beyond the clearance at offset d, it is carried by the crescent between its rim (r_p = 19 mm, centred
// at d) and the hole's edge (R_h = 20 mm). A soft wrist lets it tip onto the two points where the rim
// crosses the hole edge, so the centre of pressure lies on that chord, x_c(d) = (R_h² − r_p² − d²)/2d
// from the axis; a stiff one keeps the face flat and the centre of pressure moves out towards the
// crescent's area centroid. These tests put the settled centre of pressure (torque at the face over
// the normal force) between the two, in the offset's direction, at the task's 6 N press.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>

#include "guarded_press.hpp"
#include "sim_test_support.hpp"

namespace {

using sim_test::kPi;
using sim_test::kPegRadiusM;
using sim_test::direction;
using sim_test::centreOfPressure;

constexpr double kHoleRadiusM = 0.020;

double chordDistance(double d) {
  return (kHoleRadiusM * kHoleRadiusM - kPegRadiusM * kPegRadiusM - d * d) / (2 * d);
}

/// Distance from the peg axis of the area centroid of {|x − (d,0)| ≤ r_p, |x| ≥ R_h}, by a 10 µm grid
/// over the peg's disc (independent of the patch quadrature under test).
double crescentCentroid(double d) {
  const double h = 1e-5;
  double area = 0, moment = 0;
  for (double x = -kPegRadiusM + h / 2; x < kPegRadiusM; x += h) {
    const double half = std::sqrt(kPegRadiusM * kPegRadiusM - x * x);
    // the column's part outside the hole: |y| ≥ sqrt(R_h² − (x + d)²) when |x + d| < R_h
    const double xd = x + d;
    const double inside = std::abs(xd) < kHoleRadiusM ? std::sqrt(kHoleRadiusM * kHoleRadiusM - xd * xd) : 0.0;
    const double len = 2 * std::max(0.0, half - inside);
    area += len * h;
    moment += x * len * h;
  }
  return moment / area;
}


/// Returns the largest direction error (degrees).
double checkCentreOfPressure(const sim::WorldSpec& spec, double max_direction_error_deg) {
  double worst = 0;
  for (const double d : {0.0015, 0.002, 0.003, 0.004, 0.005}) {
    const double chord = chordDistance(d), centroid = crescentCentroid(d);
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector2d u = direction(k);
      const auto r = sim_test::guardedPress(spec, d * u);
      REQUIRE_FALSE(r.inserted);
      const Eigen::Vector2d cop = centreOfPressure(r.wrench, -spec.tool.length_m);
      INFO("d " << d * 1e3 << " mm, direction " << k << ": centre of pressure " << cop.norm() * 1e3 << " mm (chord "
                << chord * 1e3 << ", centroid " << centroid * 1e3 << "), wrench " << r.wrench.transpose());
      CHECK(cop.norm() > chord - 0.0003);
      CHECK(cop.norm() < centroid + 0.0003);
      const double error_deg = std::acos(std::clamp(cop.normalized().dot(u), -1.0, 1.0)) * 180 / kPi;
      worst = std::max(worst, error_deg);
      CHECK(error_deg < max_direction_error_deg);
      if (k == 0) WARN(sim::toString(spec.contact.model) << " k_rot " << spec.impedance.stiffness_nm_per_rad.x() << ": d " << d * 1e3
                                          << " mm: cop " << cop.norm() * 1e3 << " mm (chord " << chord * 1e3
                                          << ", centroid " << centroid * 1e3 << ")");
    }
  }
  WARN(sim::toString(spec.contact.model) << " worst direction error " << worst << " deg");
  return worst;
}

}  // namespace

TEST_CASE("flat peg landed on the ring: centre of pressure between chord and crescent centroid", "[sim][flat_face]") {
  for (const char* model : {"linear", "rigid", "hunt_crossley"}) {
    DYNAMIC_SECTION(model) {
      // The full 32-point crescent, which the default reduction (below) must reproduce.
      checkCentreOfPressure(sim_test::pegRing({std::string("contact.model=") + model, "contact.reduce_crescent=false"}),
                            std::string(model) == "rigid" ? 30.0 : 5.0);
    }
  }
}

TEST_CASE("flat peg landed on the ring with a soft wrist: centre of pressure towards the chord", "[sim][flat_face]") {
  checkCentreOfPressure(sim_test::pegRing({"impedance.stiffness_nm_per_rad=[20,20,20]"}), 5.0);
}

TEST_CASE("the crescent reduced to its moments keeps the centre of pressure (contact.reduce_crescent)",
          "[sim][flat_face][reduce]") {
  // The same bounds as the full patch's: between chord and centroid, in the offset's direction.
  for (const char* model : {"linear", "rigid"}) {
    DYNAMIC_SECTION(model) {
      checkCentreOfPressure(sim_test::pegRing({std::string("contact.model=") + model, "contact.reduce_crescent=true"}),
                            std::string(model) == "rigid" ? 30.0 : 5.0);
    }
  }
  // Exactness: solved to convergence, the reduced and the full patch carry the same wrench, so the same
  // landed centre of pressure; at the committed 10 iterations they differ by the free ring's unconverged solve.
  for (const double d : {0.0015, 0.003, 0.005}) {
    const Eigen::Vector2d offset(d * std::cos(0.7), d * std::sin(0.7));
    const auto full =
        sim_test::guardedPress(sim_test::pegRing({"solver.iterations=400", "contact.reduce_crescent=false"}), offset);
    const auto reduced =
        sim_test::guardedPress(sim_test::pegRing({"solver.iterations=400", "contact.reduce_crescent=true"}), offset);
    REQUIRE_FALSE(full.inserted);
    REQUIRE_FALSE(reduced.inserted);
    const double length_m = sim_test::pegRing().tool.length_m;
    const Eigen::Vector2d a = centreOfPressure(full.wrench, -length_m), b = centreOfPressure(reduced.wrench, -length_m);
    INFO("d " << d * 1e3 << " mm: full " << a.transpose() * 1e3 << " mm, reduced " << b.transpose() * 1e3 << " mm");
    CHECK((a - b).norm() < 20e-6);
  }
}
