#pragma once
// The robot's filtered view of the F/T sensor: a moving average of the last N samples (the guard's debounce,
// a crossing that must hold for M consecutive samples, is GuardedMotion's). No decision of the task
// is taken on one raw sample: at σ = 1 N of white force noise per axis a single sample of |F| exceeds a
// 3 N guard with probability 0.03 (χ² with 3 degrees of freedom), i.e. every 30 ms in free air, while the mean
// of 5 samples does so with probability ≈ 1e-9 and three such crossings in a row never.
#include <vector>

#include "tasks/peg_ring/types.hpp"

namespace tasks::peg_ring {

class WrenchWindow {
 public:
  /// A window of `samples` >= 1 readings. Storage is allocated here, never per sample.
  explicit WrenchWindow(int samples);
  void clear();
  void push(const Wrench& w);
  /// Mean of the samples in the window (fewer than N right after clear()); zero when empty.
  Wrench mean() const;
  int count() const { return count_; }
  int capacity() const { return static_cast<int>(ring_.size()); }

 private:
  std::vector<Wrench> ring_;
  Wrench sum_ = Wrench::Zero();
  int next_ = 0;
  int count_ = 0;
};

/// Samples of a window lasting `window_s` at the sensing period `dt_s` (at least one).
int windowSamples(double window_s, double dt_s);

}  // namespace tasks::peg_ring
