// Press tests: a sphere (one contact point) pressed into the table by a known force sinks by the
// contact law's penetration: linear δ = F/k, Hunt–Crossley δ = (F/K)^(1/n), with the two materials'
// stiffnesses combined in series. The flat peg's face patch (many points, each with its share of the
// contact) must obey the same laws as the one point of the sphere.
#include <catch2/catch.hpp>
#include <cmath>

#include "sim_test_support.hpp"

namespace {

using sim_test::kFreeZ;
using sim_test::with;


}  // namespace

TEST_CASE("linear contact penetration follows F over k in series", "[sim][contact]") {
  for (const double k_each : {2e5, 4e5, 1e6}) {
    const auto k = std::to_string(k_each);
    const auto spec = sim_test::sphereOnTable(with(kFreeZ, {"contact.model=linear",
                                                            "materials.steel.linear_stiffness_n_per_m=" + k,
                                                            "materials.wood.linear_stiffness_n_per_m=" + k}));
    for (const double force : {5.0, 20.0, 40.0}) {
      const auto world = sim_test::pressed(spec, force);
      const double expected = force / (0.5 * k_each);
      INFO("k each " << k_each << " force " << force);
      CHECK(sim_test::penetrationM(world) == Approx(expected).epsilon(0.10));
    }
  }
}

TEST_CASE("unequal linear stiffnesses combine in series", "[sim][contact]") {
  const auto spec = sim_test::sphereOnTable(with(kFreeZ, {"contact.model=linear",
                                                          "materials.steel.linear_stiffness_n_per_m=1e6",
                                                          "materials.wood.linear_stiffness_n_per_m=2.5e5"}));
  const auto world = sim_test::pressed(spec, 20.0);
  CHECK(sim_test::penetrationM(world) == Approx(20.0 / (1e6 * 2.5e5 / 1.25e6)).epsilon(0.10));
}

TEST_CASE("Hunt-Crossley penetration follows the power law", "[sim][contact]") {
  for (const double n : {1.0, 1.5, 2.0}) {
    // Pick K so that 20 N gives 0.1 mm whatever n, keeping the test in a realistic range.
    const double k_combined = 20.0 / std::pow(1e-4, n);
    const double k_each = k_combined * std::pow(2.0, n);
    const auto ks = std::to_string(k_each);
    const auto spec = sim_test::sphereOnTable(with(kFreeZ, {"contact.model=hunt_crossley",
                                                            "contact.hc_exponent=" + std::to_string(n),
                                                            "materials.steel.hc_stiffness_n_per_m_pow_n=" + ks,
                                                            "materials.wood.hc_stiffness_n_per_m_pow_n=" + ks}));
    for (const double force : {5.0, 20.0, 60.0}) {
      const auto world = sim_test::pressed(spec, force);
      INFO("n " << n << " force " << force);
      CHECK(sim_test::penetrationM(world) == Approx(std::pow(force / k_combined, 1.0 / n)).epsilon(0.10));
    }
  }
}

TEST_CASE("rigid contact barely penetrates", "[sim][contact]") {
  const auto world = sim_test::pressed(sim_test::sphereOnTable(with(kFreeZ, {"contact.model=rigid"})), 40.0);
  CHECK(std::abs(sim_test::penetrationM(world)) < 2e-5);
}

TEST_CASE("friction per material holds a tangential push below mu N and slides above", "[sim][contact]") {
  // Tool pressed with 20 N, pushed sideways with a constant force: friction mu = sqrt(0.3 * 0.5).
  const double mu = std::sqrt(0.3 * 0.5);
  for (const double ratio : {0.7, 1.3}) {
    const auto spec = sim_test::sphereOnTable({"impedance.stiffness_n_per_m=[0,0,0]",
                                               "impedance.damping_n_s_per_m=[0,0,60]",
                                               "impedance.stiffness_nm_per_rad=[50,50,50]"});
    sim::World world(spec, 1);
    sim::Wrench ff = sim::Wrench::Zero();
    ff[2] = -20.0;
    world.commandFeedforward(ff);
    sim_test::run(world, 0.2);
    const double x0 = world.toolTipPose().translation().x();
    ff[0] = ratio * mu * 20.0;
    world.commandFeedforward(ff);
    sim_test::run(world, 0.3);
    const double moved = world.toolTipPose().translation().x() - x0;
    INFO("push ratio " << ratio << " moved " << moved);
    if (ratio < 1) CHECK(std::abs(moved) < 2e-4);
    else CHECK(moved > 5e-3);
  }
}

TEST_CASE("a flat peg face pressed on the table obeys the contact laws as one contact", "[sim][contact][flat_face]") {
  for (const double force : {5.0, 20.0, 40.0}) {
    INFO("force " << force);
    const auto linear = sim_test::pressed(sim_test::pegOnTable(with(kFreeZ, {"contact.model=linear"})), force);
    CHECK(sim_test::penetrationM(linear) == Approx(force / 2e5).epsilon(0.10));  // 4e5 N/m each, in series
    const double k_hc = 4e8 / std::pow(2.0, 1.5);                                 // 4e8 N/m^1.5 each, n = 1.5
    const auto hc = sim_test::pressed(sim_test::pegOnTable(with(kFreeZ, {"contact.model=hunt_crossley"})), force);
    CHECK(sim_test::penetrationM(hc) == Approx(std::pow(force / k_hc, 1.0 / 1.5)).epsilon(0.10));
    // Rigid: the patch's stiff spring (1e7 N/m): a few µm at most.
    const auto rigid = sim_test::pressed(sim_test::pegOnTable(with(kFreeZ, {"contact.model=rigid"})), force);
    CHECK(std::abs(sim_test::penetrationM(rigid)) < 2e-5);
  }
}
