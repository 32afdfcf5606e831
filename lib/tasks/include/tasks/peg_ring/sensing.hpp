#pragma once
// The paper's force-based decisions (§III.B.1): contact when |f| > h1; success when |f − f_d| < h2.
// f is the 6-D wrench; in |f − f_d| the torques are divided by a length (default: the peg's radius), so
// a torque counts as the force that would produce it at the peg's rim and both halves are in newtons.
#include "tasks/peg_ring/spec.hpp"
#include "tasks/peg_ring/types.hpp"

namespace tasks::peg_ring {

/// |f| of the force half only: the contact test (torques alone do not make a contact).
inline double forceMagnitude(const Wrench& w) { return w.head<3>().norm(); }

inline bool inContact(const Wrench& w, const SensingSpec& s) { return forceMagnitude(w) > s.contact_threshold_n; }

/// sqrt(|F − F_d|² + (|τ − τ_d| / torque_length)²), in newtons.
inline double wrenchDistance(const Wrench& w, const Wrench& w_d, const SensingSpec& s) {
  const Wrench d = w - w_d;
  return std::sqrt(d.head<3>().squaredNorm() + d.tail<3>().squaredNorm() / (s.torque_length_m * s.torque_length_m));
}

inline bool looksInserted(const Wrench& w, const Wrench& w_d, const SensingSpec& s) {
  return inContact(w, s) && wrenchDistance(w, w_d, s) < s.success_threshold_n;
}

}  // namespace tasks::peg_ring
