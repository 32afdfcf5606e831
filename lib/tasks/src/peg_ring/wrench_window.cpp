#include "tasks/peg_ring/wrench_window.hpp"

#include <cmath>

namespace tasks::peg_ring {

WrenchWindow::WrenchWindow(int samples) : ring_(static_cast<std::size_t>(samples < 1 ? 1 : samples)) {}

void WrenchWindow::clear() {
  sum_.setZero();
  next_ = count_ = 0;
}

void WrenchWindow::push(const Wrench& w) {
  const int n = capacity();
  if (count_ == n) sum_ -= ring_[static_cast<std::size_t>(next_)];
  else ++count_;
  ring_[static_cast<std::size_t>(next_)] = w;
  sum_ += w;
  next_ = (next_ + 1) % n;
  // The running sum would collect rounding error over a long run: re-add it once per lap (exact again).
  if (next_ == 0) {
    sum_.setZero();
    for (const auto& s : ring_) sum_ += s;
  }
}

Wrench WrenchWindow::mean() const { return count_ > 0 ? Wrench(sum_ / count_) : Wrench::Zero(); }

int windowSamples(double window_s, double dt_s) {
  const long n = std::lround(window_s / dt_s);
  return n < 1 ? 1 : static_cast<int>(n);
}

}  // namespace tasks::peg_ring
