#pragma once
// The two baselines that do not learn: an Archimedean spiral search (the industrial standard) and
// uniform random probing of the uncertainty disk. Both ignore the wrench except to know they failed.
#include "common/random.hpp"
#include "tasks/peg_ring/policy.hpp"

namespace tasks::peg_ring {

/// Point k >= 0 of the Archimedean spiral r = b·θ, b = pitch/2π, at arc length k·step from the centre:
/// θ solves s(θ) = (b/2)(θ√(1+θ²) + asinh θ) = k·step (Newton). With pitch and step <= the clearance,
/// every point of the disk lies within ~0.71·clearance of some probe, so the hole cannot be stepped over.
Eigen::Vector2d spiralOffset(int k, double pitch_m, double step_m);

class SpiralPolicy final : public Policy {
 public:
  explicit SpiralPolicy(const PolicySpec& spec);
  const char* name() const override { return "spiral"; }
  void calibrate(const std::vector<LabelledSample>&) override {}
  void beginInsertion(const Eigen::Vector2d& start_point_m) override;
  Eigen::Vector2d nextPoint(const AttemptObservation& failed, int attempt) override;
  void endInsertion(const std::vector<AttemptObservation>&, bool) override {}
  std::optional<Eigen::Vector2d> predictCorrection(const Wrench&) const override { return std::nullopt; }
  int modelSamples() const override { return 0; }

 private:
  PolicySpec spec_;
  Eigen::Vector2d centre_m_ = Eigen::Vector2d::Zero();
  int k_ = 0;  ///< index of the last spiral point used
};

class RandomPolicy final : public Policy {
 public:
  RandomPolicy(const PolicySpec& spec, std::uint64_t seed);
  const char* name() const override { return "random"; }
  void calibrate(const std::vector<LabelledSample>&) override {}
  void beginInsertion(const Eigen::Vector2d& start_point_m) override { centre_m_ = start_point_m; }
  /// Uniform over the disk of radius search_radius_m around the start point (rejection from the square).
  Eigen::Vector2d nextPoint(const AttemptObservation& failed, int attempt) override;
  void endInsertion(const std::vector<AttemptObservation>&, bool) override {}
  std::optional<Eigen::Vector2d> predictCorrection(const Wrench&) const override { return std::nullopt; }
  int modelSamples() const override { return 0; }

 private:
  PolicySpec spec_;
  common::Random rng_;
  Eigen::Vector2d centre_m_ = Eigen::Vector2d::Zero();
};

}  // namespace tasks::peg_ring
