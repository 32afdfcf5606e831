#pragma once
// The paper's §III.B.4: after the insertion succeeds at attempt n, the successful point p* is taken as the
// hole, and each failed attempt i < n is relabelled with the move that would have been right:
//     x_i* = p* − p_i = Σ_{j=i}^{n-1} (p_{j+1} − p_j)      (the sum of the later moves)
// The label uses only the robot's own insertion points, never the ring's true position. p* is anywhere in the
// region from which the peg slides in (measured: |p* − c| 0.60 mm RMS), so the option policy.relabel
// "located_centre" replaces it by the centre the cell locates inside the clearance after the success.
#include <vector>

#include "tasks/peg_ring/types.hpp"

namespace tasks::peg_ring {

/// Corrections p* − p_i for i = 0 .. n−2 of the points p_0 .. p_{n−1} (p* = p_{n−1}). Empty for n < 2.
std::vector<Eigen::Vector2d> relabelCorrections(const std::vector<Eigen::Vector2d>& points);
/// Corrections h − p_i for i = 0 .. n−2 towards a hole `hole_m` that the cell located (not p_{n−1}).
std::vector<Eigen::Vector2d> relabelCorrections(const std::vector<Eigen::Vector2d>& points,
                                                const Eigen::Vector2d& hole_m);

/// The failed attempts of a successful insertion as training samples (wrench_i, p* − p_i). The last
/// attempt (the success) gives no sample: its wrench is the success signature, not a contact offset. An
/// attempt the cell saw disturbed gives no sample either (its point still counts in the later labels). When
/// the successful attempt carries a located centre (AttemptObservation::located), the labels point there.
std::vector<LabelledSample> relabelAttempts(const std::vector<AttemptObservation>& attempts);

}  // namespace tasks::peg_ring
