#pragma once
// What the peg-ring task reads of the simulator's truth (sim::GroundTruth, the same for every world): the
// ring's true pose and whether the peg is in its hole. For the logs and the scoring; of the policies only
// `oracle` is handed the ring's centre (run.hpp).
#include <Eigen/Geometry>

#include "sim/world.hpp"

namespace tasks::peg_ring {

struct RingTruth {
  Eigen::Isometry3d ring_pose = Eigen::Isometry3d::Identity();  ///< the hole's top-face centre, z up
  double insertion_depth_m = 0;  ///< the tip below the ring's top face (< 0: above)
  bool inserted = false;         ///< at least ring.insertion_depth_m deep and inside the hole
};

/// The ring's truth in `truth` (its body "ring"), with the hole's size and the depth that counts as inserted
/// from the world's ring.
RingTruth ringTruth(const sim::GroundTruth& truth, const sim::RingSpec& ring);

}  // namespace tasks::peg_ring
