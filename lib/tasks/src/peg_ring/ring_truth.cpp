#include "tasks/peg_ring/ring_truth.hpp"

namespace tasks::peg_ring {

RingTruth ringTruth(const sim::GroundTruth& truth, const sim::RingSpec& ring) {
  RingTruth out;
  out.ring_pose = truth.pose("ring");
  const Eigen::Vector3d tip_in_ring = out.ring_pose.inverse() * truth.tool_tip_pose.translation();
  out.insertion_depth_m = -tip_in_ring.z();
  out.inserted = out.insertion_depth_m >= ring.insertion_depth_m && tip_in_ring.head<2>().norm() < 0.5 * ring.inner_diameter_m;
  return out;
}

}  // namespace tasks::peg_ring
