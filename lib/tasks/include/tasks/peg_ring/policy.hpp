#pragma once
// A search policy of the peg-ring task: where to insert next after a failed attempt. The policy sees only
// what the robot sees (its own insertion points and the contact wrench), never the ring's true position.
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "tasks/peg_ring/spec.hpp"
#include "tasks/peg_ring/types.hpp"

namespace tasks::peg_ring {

class Policy {
 public:
  virtual ~Policy() = default;
  virtual const char* name() const = 0;
  /// Setup: labelled calibration probes (the paper's initialization). Policies without a model ignore them.
  virtual void calibrate(const std::vector<LabelledSample>& samples) = 0;
  /// A new insertion starts at `start_point_m` (the robot's belief of the hole, 1–5 mm off in truth).
  virtual void beginInsertion(const Eigen::Vector2d& start_point_m) = 0;
  /// After failed attempt number `attempt` (1-based): the next insertion point.
  virtual Eigen::Vector2d nextPoint(const AttemptObservation& failed, int attempt) = 0;
  /// The insertion ended; on success attempts.back() is the successful point p*. Learning happens here.
  virtual void endInsertion(const std::vector<AttemptObservation>& attempts, bool succeeded) = 0;
  /// The model's correction for a wrench, for evaluation logs; empty for policies without a model.
  virtual std::optional<Eigen::Vector2d> predictCorrection(const Wrench& wrench) const = 0;
  /// Training samples in the model (0 for policies without one).
  virtual int modelSamples() const = 0;
  /// Greville's new-direction branches taken by the updates so far (0 for other policies).
  virtual int modelNewDirections() const { return 0; }
};

/// The policy an experiment names. `seed` feeds the policy's own RNG (random probing, BLS weights).
/// `true_centre` (the ring's true centre, world xy) is handed to `oracle` only, which must have it.
std::unique_ptr<Policy> makePolicy(const PolicySpec& spec, std::uint64_t seed,
                                   std::function<Eigen::Vector2d()> true_centre = {});

/// Clips a correction to `max_length_m` keeping its direction (a wrong model must not fling the arm).
Eigen::Vector2d clipCorrection(const Eigen::Vector2d& correction_m, double max_length_m);

}  // namespace tasks::peg_ring
