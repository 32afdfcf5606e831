#pragma once
// The two policies that bound a learned one from either side.
//
// `torque_direction` is the no-learning rule: the wrench of a peg resting on the rim says where the hole is
// (the torque turns with the offset) but hardly how far, so it steps a fixed `policy.torque_step_m` (default:
// the calibration radius) along the torque-implied direction. The angle between the torque's xy part and
// the direction to the hole is the circular mean over the calibration probes: the rule is calibrated like the
// BLS, on the same K samples, and never updated.
//
// `oracle` READS GROUND TRUTH: after a failed attempt it goes to the ring's true centre. No robot has that
// information; it is the protocol's floor (the first, blind attempt still fails whenever the start offset
// exceeds the capture radius), reported for reference only. It is the only policy given the truth.
#include <functional>

#include "tasks/peg_ring/policy.hpp"

namespace tasks::peg_ring {

class TorqueDirectionPolicy final : public Policy {
 public:
  explicit TorqueDirectionPolicy(const PolicySpec& spec) : spec_(spec) {}
  const char* name() const override { return "torque_direction"; }
  /// Fits the torque-to-hole angle (circular mean of angle(label) − angle(τ_xy) over the samples).
  void calibrate(const std::vector<LabelledSample>& samples) override;
  void beginInsertion(const Eigen::Vector2d& start_point_m) override { start_m_ = start_point_m; }
  Eigen::Vector2d nextPoint(const AttemptObservation& failed, int attempt) override;
  void endInsertion(const std::vector<AttemptObservation>&, bool) override {}
  /// The rule's step, logged like a model's correction (its first-correction error is then comparable).
  std::optional<Eigen::Vector2d> predictCorrection(const Wrench& wrench) const override;
  int modelSamples() const override { return 0; }
  double torqueAngleRad() const { return angle_rad_; }

 private:
  PolicySpec spec_;
  double angle_rad_ = 0;
  Eigen::Vector2d start_m_ = Eigen::Vector2d::Zero();
};

/// The ring's true centre (world xy) at the time of the call.
using TrueCentre = std::function<Eigen::Vector2d()>;

class OraclePolicy final : public Policy {
 public:
  explicit OraclePolicy(TrueCentre true_centre) : true_centre_(std::move(true_centre)) {}
  const char* name() const override { return "oracle"; }
  void calibrate(const std::vector<LabelledSample>&) override {}
  void beginInsertion(const Eigen::Vector2d&) override {}
  Eigen::Vector2d nextPoint(const AttemptObservation&, int) override { return true_centre_(); }
  void endInsertion(const std::vector<AttemptObservation>&, bool) override {}
  std::optional<Eigen::Vector2d> predictCorrection(const Wrench&) const override { return std::nullopt; }
  int modelSamples() const override { return 0; }

 private:
  TrueCentre true_centre_;
};

}  // namespace tasks::peg_ring
