#include "ft_sensor_model.hpp"

#include <cmath>

namespace sim::detail {

FtSensorModel::FtSensorModel(const SensorSpec& spec, std::uint64_t seed)
    : spec_(spec),
      period_s_(1.0 / spec.rate_hz),
      alpha_(spec.lowpass_cutoff_hz > 0 ? 1.0 - std::exp(-2.0 * 3.14159265358979323846 * spec.lowpass_cutoff_hz * period_s_) : 1.0),
      rng_(seed),
      bias_(spec.bias) {}

void FtSensorModel::offer(double time_s, const Vector6d& true_wrench) {
  // Half a physics step of slack keeps the sample grid from slipping through rounding of t.
  if (started_ && time_s + 1e-9 < next_sample_s_) return;
  // The walk's draws come after the noise's, and only when it is on, so a world without drift keeps its noise.
  Vector6d measured = true_wrench + bias_;
  for (int i = 0; i < 6; ++i) {
    const double sigma = i < 3 ? spec_.force_noise_std_n : spec_.torque_noise_std_nm;
    if (sigma > 0) measured[i] += sigma * rng_.normal();
  }
  for (int i = 0; i < 6; ++i) {
    const double walk = i < 3 ? spec_.bias_walk_force_n_per_sqrt_s : spec_.bias_walk_torque_nm_per_sqrt_s;
    if (walk > 0) bias_[i] += walk * std::sqrt(period_s_) * rng_.normal();
  }
  if (!started_) {
    output_ = measured;  // the filter starts at the first sample, not at zero
    started_ = true;
    next_sample_s_ = time_s;
  } else {
    output_ += alpha_ * (measured - output_);
  }
  next_sample_s_ += period_s_;
}

}  // namespace sim::detail
