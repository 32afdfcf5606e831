#pragma once
// What a real 6-axis F/T sensor does to the true wrench: sample-and-hold at its own rate, add a
// bias (constant, or drifting as a random walk) and white Gaussian noise, then a first-order low-pass
// (its DSP filter).
#include <Eigen/Core>
#include <cstdint>

#include "common/random.hpp"
#include "sim/world_spec.hpp"

namespace sim::detail {

class FtSensorModel {
 public:
  using Vector6d = Eigen::Matrix<double, 6, 1>;

  FtSensorModel(const SensorSpec& spec, std::uint64_t seed);

  /// Offers the true (tared, sensor-frame) wrench at sim time `time_s`; a sample is taken when one is due.
  void offer(double time_s, const Vector6d& true_wrench);
  const Vector6d& reading() const { return output_; }

 private:
  SensorSpec spec_;
  double period_s_;
  double alpha_;  ///< low-pass gain per sample: 1 − exp(−2π f_c T)
  double next_sample_s_ = 0.0;
  bool started_ = false;
  common::Random rng_;
  Vector6d bias_;  ///< the current bias: spec.bias plus the walk so far
  Vector6d output_ = Vector6d::Zero();
};

}  // namespace sim::detail
