// The peg-ring task decides success by the wrench alone (|w − w_centre| < h2, torques over the peg
// radius), so the simulated peg end must make "inserted and pressed on the table" and "landed on the
// ring top" give wrenches that do not overlap. The committed flat end (worlds/peg_ring.json) meets the
// table and the ring through the face patch (lib/sim/src/flat_face_patch.hpp); the crowned end
// (tool.end_crown_radius_m > 0) touches the table at one point on the axis and the ring at the point of
// the hole's edge nearest the axis. These tests check both through the wrench, at the task's press force.
#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "guarded_press.hpp"
#include "sim_test_support.hpp"

namespace {

using sim_test::kPi;
using sim_test::kPegRadiusM;
using sim_test::direction;
using sim_test::centreOfPressure;



struct Sweep {
  double max_inserted_n = 0;  ///< max over inserted presses of |w − w_centre|
  double min_landed_n = 1e9;  ///< min over landed presses
  std::map<double, double> min_landed_by_offset_n;
};

Sweep sweep(const sim::WorldSpec& spec, const std::vector<double>& landed_offsets) {
  const auto centre = sim_test::guardedPress(spec, {0, 0});
  REQUIRE(centre.inserted);
  Sweep s;
  std::vector<double> offsets = {0.0002, 0.0004, 0.0006, 0.0008};
  offsets.insert(offsets.end(), landed_offsets.begin(), landed_offsets.end());
  for (const double d : offsets) {
    for (int k = 0; k < 8; ++k) {
      const auto r = sim_test::guardedPress(spec, d * direction(k));
      const double distance = sim_test::wrenchDistanceN(r.wrench, centre.wrench, kPegRadiusM);
      INFO("offset " << d * 1e3 << " mm, direction " << k << ": wrench " << r.wrench.transpose());
      REQUIRE(r.contact);
      REQUIRE(r.inserted == (d < 0.001));
      if (r.inserted) s.max_inserted_n = std::max(s.max_inserted_n, distance);
      else s.min_landed_n = std::min(s.min_landed_n, distance);
      if (!r.inserted) {
        auto [it, fresh] = s.min_landed_by_offset_n.emplace(d, distance);
        if (!fresh) it->second = std::min(it->second, distance);
      }
    }
  }
  return s;
}

const std::vector<double> kLandedOffsets = {0.0012, 0.0015, 0.002, 0.003, 0.004, 0.005, 0.006, 0.008, 0.010};

}  // namespace

TEST_CASE("flat peg end separates inserted from landed wrenches at the task press force", "[sim][peg_end]") {
  // The detection margin of the success test |w − w_centre| < h2: every landed press from 1.2 to 10 mm
  // is farther from the centre calibration than every inserted one, by more than 1.5 N (linear,
  // Hunt-Crossley) and 0.4 N (rigid). The landed distance falls with d (measured, linear: 5.0 N at
  // 1.2 mm, 2.9 N at 5 mm, 2.0 N at 10 mm; inserted < 1e-11 N): the crescent grows towards the axis. The
  // rigid model's stiff patch lets the peg pivot on the chord, which passes behind the axis beyond
  // d = sqrt(R_h² − r_p²) = 6.2 mm: 0.52 N at 10 mm.
  for (const char* model : {"linear", "rigid", "hunt_crossley"}) {
    const Sweep s = sweep(sim_test::pegRing({std::string("contact.model=") + model}), kLandedOffsets);
    std::ostringstream by_offset;
    for (const auto& [d, n] : s.min_landed_by_offset_n) by_offset << ' ' << d * 1e3 << " mm: " << n;
    INFO(model << ": max inserted " << s.max_inserted_n << " N, min landed " << s.min_landed_n << " N;" << by_offset.str());
    CHECK(s.min_landed_n - s.max_inserted_n > (std::string(model) == "rigid" ? 0.4 : 1.5));
  }
}

TEST_CASE("crowned peg end separates inserted from landed wrenches at the task press force", "[sim][peg_end]") {
  // Measured: inserted < 1e-5 N (rigid 0.1 N); landed > 3 N (linear), 1.9 N (Hunt-Crossley, whose
  // larger lateral force at the tip offsets the torque).
  for (const char* model : {"linear", "rigid", "hunt_crossley"}) {
    const Sweep s =
        sweep(sim_test::pegRing({std::string("contact.model=") + model, "tool.end_crown_radius_m=0.5"}),
              {0.0012, 0.002, 0.003, 0.005, 0.008});
    INFO(model << ": max inserted " << s.max_inserted_n << " N, min landed " << s.min_landed_n << " N");
    CHECK(s.min_landed_n - s.max_inserted_n > 1.5);
  }
}

TEST_CASE("flat peg pressed on the table reads its centre of pressure on the axis", "[sim][peg_end]") {
  // The face patch on the table: a centre point and a rim ring sharing the face's area, so a level
  // face pressed straight down has its centre of pressure on the axis (Bullet's own flat cylinder put
  // it anywhere on the face: up to 2.4 N in the task's wrench distance).
  for (const char* model : {"linear", "rigid", "hunt_crossley"}) {
    const auto spec = sim_test::pegRing({std::string("contact.model=") + model});
    for (const double d : {0.0, 0.0004, 0.0008}) {
      for (int k = 0; k < 8; ++k) {
        const auto r = sim_test::guardedPress(spec, d * direction(k));
        REQUIRE(r.inserted);
        INFO(model << ": offset " << d * 1e3 << " mm, direction " << k << ": wrench " << r.wrench.transpose());
        CHECK(r.wrench[2] == Approx(6.0).epsilon(0.05));
        // measured: 1e-12 m (linear, Hunt-Crossley), 0.26 mm (rigid: the stiff patch settles a few µrad tipped)
        CHECK(centreOfPressure(r.wrench, -spec.tool.length_m).norm() < 5e-4);
        CHECK(r.wrench.tail<3>().norm() < 3e-3);
      }
    }
  }
}

TEST_CASE("crowned peg pressed on the table reads its centre of pressure on the axis", "[sim][peg_end]") {
  const auto spec = sim_test::pegRing({"tool.end_crown_radius_m=0.5"});
  const double tip_z = -spec.tool.length_m;  // sensor frame: the tip is L below the mount face
  for (const double d : {0.0, 0.0004, 0.0008}) {
    for (int k = 0; k < 8; ++k) {
      const auto r = sim_test::guardedPress(spec, d * direction(k));
      REQUIRE(r.inserted);
      INFO("offset " << d * 1e3 << " mm, direction " << k << ": wrench " << r.wrench.transpose());
      CHECK(r.wrench[2] == Approx(6.0).epsilon(0.05));
      CHECK(centreOfPressure(r.wrench, tip_z).norm() < 1e-5);  // torque ≈ 0: one contact on the axis
      CHECK(r.wrench.tail<3>().norm() < 1e-4);
    }
  }
}

TEST_CASE("crowned peg landed on the ring presses at the hole edge nearest its axis", "[sim][peg_end]") {
  // At offset d along u the crown's lowest point over the ring top is the hole's edge at ρ = 20 mm − d
  // from the peg axis along u: the wrench's line of action crosses the ring-top plane there, so the
  // torque is ≈ F_z ρ (u × z), pointing the way the offset does. The crown meets the straight edge of
  // a ring piece over a patch of half-length sqrt(2 R δ) (≈ 5 mm at R = 0.5 m, δ = 30 µm), which
  // Bullet carries on a few manifold points: the centre of pressure moves along the edge by up to
  // 3.3 mm and inwards by up to 2.6 mm (measured over these 24 presses), never outwards.
  // The lateral force points back towards the hole (the cap's normal is tilted by ρ / R).
  const auto spec = sim_test::pegRing({"tool.end_crown_radius_m=0.5"});
  const double hole_radius = 0.5 * spec.ring->inner_diameter_m;
  for (const double d : {0.0012, 0.003, 0.008}) {
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector2d u = direction(k);
      const auto r = sim_test::guardedPress(spec, d * u);
      REQUIRE_FALSE(r.inserted);
      const double lever = hole_radius - d;
      const double crown = lever * lever / (2.0 * spec.tool.end_crown_radius_m);
      const Eigen::Vector2d cop = centreOfPressure(r.wrench, -spec.tool.length_m + crown);
      INFO("offset " << d * 1e3 << " mm, direction " << k << ": wrench " << r.wrench.transpose() << ", centre of pressure "
                     << cop.transpose() * 1e3 << " mm, expected " << (lever * u).transpose() * 1e3);
      CHECK(cop.norm() - lever < 0.0005);
      CHECK(cop.norm() - lever > -0.0035);
      CHECK(cop.normalized().dot(u) > std::cos(20 * kPi / 180));
      CHECK(r.wrench.head<2>().dot(u) < 0);
    }
  }
}
