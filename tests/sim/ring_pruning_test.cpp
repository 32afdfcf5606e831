// The tool–ring narrow phase skips ring pieces that separating planes prove out of reach. Skipped
// pairs carry no solved contact, so the dynamics must match Bullet's own compound algorithm up to
// the history of Bullet's contact manifolds: same outcomes, same wrenches within that noise. On the
// ring a crowned end meets an edge over a patch whose centre of pressure the manifold places within
// ±3 mm (tests/sim/peg_end_signature_test.cpp): ≈ 0.02 N·m at 6 N. A lost contact would instead
// change the normal force by newtons or let the peg sink.
#include <catch2/catch.hpp>
#include <cmath>

#include "guarded_press.hpp"
#include "sim/probe.hpp"
#include "sim_test_support.hpp"

namespace {

using sim_test::kPi;
}

TEST_CASE("pruned ring narrow phase reproduces the unpruned presses", "[sim][pruning]") {
  for (const char* crown : {"0.5", "0"}) {
    const auto pruned = sim_test::pegRing({std::string("tool.end_crown_radius_m=") + crown});
    const auto full = sim_test::pegRing({std::string("tool.end_crown_radius_m=") + crown, "contact.prune_ring_pieces=false"});
    for (const double d : {0.0, 0.0006, 0.002, 0.005}) {
      for (int k = 0; k < 4; ++k) {
        const double a = k * kPi / 2 + 0.3;
        const Eigen::Vector2d offset = d * Eigen::Vector2d(std::cos(a), std::sin(a));
        const auto p = sim_test::guardedPress(pruned, offset);
        const auto f = sim_test::guardedPress(full, offset);
        INFO("crown " << crown << " offset " << offset.transpose() * 1e3 << " mm: pruned " << p.wrench.transpose()
                      << ", full " << f.wrench.transpose());
        CHECK(p.inserted == f.inserted);
        CHECK(p.insertion_depth_m == Approx(f.insertion_depth_m).margin(5e-5));
        CHECK((p.wrench.head<3>() - f.wrench.head<3>()).norm() < 0.2);
        CHECK((p.wrench.tail<3>() - f.wrench.tail<3>()).norm() < 0.025);
      }
    }
  }
}

TEST_CASE("pruned ring narrow phase keeps the probe's outcome", "[sim][pruning]") {
  // The harsher probe press (30 N set point, 50 mm/s): the full crescent of a landed peg touches.
  // Forces are not compared here: the impact peak depends on the solver's ordering of a dozen
  // simultaneous contacts, and the settled normal force on an inclined edge contact may sit anywhere
  // in the friction cone (measured: 26.4 N vs 28.0 N at 3 mm).
  const auto pruned = sim_test::pegRing();
  const auto full = sim_test::pegRing({"contact.prune_ring_pieces=false"});
  for (const double d : {0.0005, 0.003}) {
    const auto p = sim::runProbe(pruned, 1, {d, 0.0});
    const auto f = sim::runProbe(full, 1, {d, 0.0});
    INFO("offset " << d * 1e3 << " mm: pruned " << p.wrench.transpose() << ", full " << f.wrench.transpose());
    CHECK(p.inserted == f.inserted);
    CHECK(p.contact_time_s == f.contact_time_s);
    CHECK(p.insertion_depth_m == Approx(f.insertion_depth_m).margin(1e-4));
    CHECK(p.ring_shift_m < 1e-4);
  }
}
