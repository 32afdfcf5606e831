// Rollouts step four dimensions at once (detail::rk4Steps, detail::semiImplicitEulerSteps, cloned per
// instruction set); the Ceres trajectory fit steps one scalar (or Jet) at a time with the same
// template. Both must give the same bits, or a fitted skill would not replay exactly what the fit
// optimized, and results would depend on the CPU the vector code runs on.
#include <catch2/catch.hpp>
#include <cstring>
#include <vector>

#include "../../lib/dmp/src/integration.hpp"
#include "common/random.hpp"

namespace {

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

struct Inputs {
  std::vector<double> x, v, g, f1, f2, f4;
  double k = 0, d = 0, h = 0;
};

// Values of the sizes a rollout meets (positions ~1 m, forcing up to 1e3), plus exact zeros.
Inputs randomInputs(int padded, common::Random& rng) {
  Inputs in;
  for (auto* values : {&in.x, &in.v, &in.g, &in.f1, &in.f2, &in.f4}) {
    values->resize(static_cast<std::size_t>(padded));
    for (double& value : *values)
      value =
          rng.uniform(0.0, 1.0) < 0.1 ? 0.0 : rng.normal(0.0, 1.0) * std::pow(10.0, 3.0 * rng.uniform(0.0, 1.0) - 1.0);
  }
  in.d = 5.0 + 45.0 * rng.uniform(0.0, 1.0);
  in.k = in.d * in.d / 4.0;
  in.h = 1e-4 + 2e-3 * rng.uniform(0.0, 1.0);
  return in;
}

}  // namespace

TEST_CASE("vector rk4 and euler steps equal the scalar steps bit for bit in every dimension") {
  common::Random rng(17);
  for (int padded : {4, 8, 12}) {
    for (int trial = 0; trial < 200; ++trial) {
      Inputs rk4 = randomInputs(padded, rng);
      Inputs euler = rk4;
      std::vector<double> x = rk4.x, v = rk4.v, xe = rk4.x, ve = rk4.v;
      for (int r = 0; r < padded; ++r) {
        const auto i = static_cast<std::size_t>(r);
        dmp::detail::rk4Step(x[i], v[i], rk4.g[i], rk4.f1[i], rk4.f2[i], rk4.f4[i], rk4.k, rk4.d, rk4.h);
        dmp::detail::semiImplicitEulerStep(xe[i], ve[i], rk4.g[i], rk4.f1[i], rk4.k, rk4.d, rk4.h);
      }
      dmp::detail::rk4Steps(rk4.x.data(), rk4.v.data(), rk4.g.data(), rk4.f1.data(), rk4.f2.data(), rk4.f4.data(),
                            rk4.k, rk4.d, rk4.h, padded);
      dmp::detail::semiImplicitEulerSteps(euler.x.data(), euler.v.data(), euler.g.data(), euler.f1.data(), euler.k,
                                          euler.d, euler.h, padded);
      for (std::size_t i = 0; i < x.size(); ++i) {
        INFO("padded " << padded << " trial " << trial << " dimension " << i);
        REQUIRE(sameBits(rk4.x[i], x[i]));
        REQUIRE(sameBits(rk4.v[i], v[i]));
        REQUIRE(sameBits(euler.x[i], xe[i]));
        REQUIRE(sameBits(euler.v[i], ve[i]));
      }
    }
  }
}

TEST_CASE("vector steps move the state: one rk4 step from rest under a forcing accelerates along it") {
  // Guards against a kernel that leaves its arrays untouched (which would pass a comparison of two
  // copies of the input): x0 = g = 0, v0 = 0, constant forcing F gives v(h) = F h (1 - d h / 2) + O(h^3), x(h) = F h^2 / 2 (1 + O(h)).
  std::vector<double> x(4, 0.0), v(4, 0.0), g(4, 0.0), f = {1.0, -2.0, 0.5, 0.0};
  const double k = 100.0, d = 20.0, h = 1e-3;
  dmp::detail::rk4Steps(x.data(), v.data(), g.data(), f.data(), f.data(), f.data(), k, d, h, 4);
  for (std::size_t i = 0; i < 4; ++i) {
    const double expected_v = f[i] * h * (1.0 - d * h / 2.0);
    CHECK(v[i] == Approx(expected_v).epsilon(1e-4).margin(1e-15));
    CHECK(x[i] == Approx(f[i] * h * h / 2.0).epsilon(1e-2).margin(1e-15));
  }
}
