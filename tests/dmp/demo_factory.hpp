#pragma once
// Synthetic demonstrations for the dmp tests: minimum-jerk paths through via points, optionally with
// seeded Gaussian noise. Test-only; the committed demos come from lib/dmp/tools/make_demos.cpp.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "common/random.hpp"
#include "dmp/demo.hpp"
#include "dmp/min_jerk.hpp"

namespace dmp_test {

/// knots: columns are via points, spread evenly over `duration_s`; `samples` uniform samples.
inline dmp::Demo minJerkDemo(const Eigen::MatrixXd& knots, double duration_s, int samples, double noise_m = 0,
                             unsigned seed = 1) {
  const Eigen::VectorXd knot_t = Eigen::VectorXd::LinSpaced(knots.cols(), 0.0, duration_s);
  dmp::Demo demo;
  demo.source = "synthetic";
  const char* names[] = {"x", "y", "z", "w"};
  for (Eigen::Index r = 0; r < knots.rows(); ++r) demo.columns.push_back(r < 4 ? names[r] : "q" + std::to_string(r));
  demo.t_s = Eigen::VectorXd::LinSpaced(samples, 0.0, duration_s);
  demo.position = dmp::minimumJerk(knot_t, knots, demo.t_s);
  if (noise_m > 0) {
    common::Random rng(seed);
    for (Eigen::Index i = 0; i < demo.position.size(); ++i) demo.position.data()[i] += rng.normal(0.0, noise_m);
  }
  return demo;
}

/// A pick-and-place arc in 3-D: lift, move along x, lower (the shape of the transfer skill).
inline Eigen::MatrixXd arcKnots() {
  Eigen::MatrixXd k(3, 4);
  k << 0.0, 0.05, 0.25, 0.30,  //
      0.0, 0.01, 0.03, 0.0,    //
      0.0, 0.10, 0.10, 0.0;
  return k;
}

}  // namespace dmp_test

#include "dmp/fit.hpp"

namespace dmp_test {

/// The arc demo fitted once per variant (ceres, 30 basis); shared by the rollout tests.
inline const dmp::SkillSpec& arcSkill(dmp::Variant variant) {
  static const auto fit = [](dmp::Variant v) {
    dmp::FitOptions options;
    options.variant = v;
    return dmp::fitSkill({minJerkDemo(arcKnots(), 1.0, 300)}, options);
  };
  static const dmp::SkillSpec classic = fit(dmp::Variant::classic), rotation = fit(dmp::Variant::rotation),
                              modified = fit(dmp::Variant::modified);
  return variant == dmp::Variant::classic ? classic : variant == dmp::Variant::rotation ? rotation : modified;
}

}  // namespace dmp_test
