#pragma once
// A physics blow-up (NaN, deep penetration, a body flying off): the trial that caused it failed, the
// program did not. Callers catch it per trial and record it; it is not a user-input error.
#include <stdexcept>
#include <string>

namespace sim {

class PhysicsError : public std::runtime_error {
 public:
  PhysicsError(double time_s, const std::string& what)
      : std::runtime_error("physics blow-up at t=" + std::to_string(time_s) + " s: " + what), time_s_(time_s) {}
  double timeS() const noexcept { return time_s_; }

 private:
  double time_s_;
};

}  // namespace sim
