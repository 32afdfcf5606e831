#include "sim/arm_chain.hpp"

#include <stdexcept>

namespace sim {

void armLinkPoses(const ArmChain& chain, const Eigen::VectorXd& q, std::vector<Eigen::Isometry3d>& out) {
  out.resize(chain.joints.size());
  Eigen::Isometry3d parent = chain.base_pose;
  for (std::size_t i = 0; i < chain.joints.size(); ++i) {
    const ArmJoint& j = chain.joints[i];
    if (j.index >= q.size()) throw std::invalid_argument("armLinkPoses: joint '" + j.name + "' has no position in q");
    Eigen::Isometry3d link = parent * j.origin;
    if (j.type == ArmJoint::Type::revolute) link.rotate(Eigen::AngleAxisd(q[j.index], j.axis));
    if (j.type == ArmJoint::Type::prismatic) link.translate(q[j.index] * j.axis);
    out[i] = link;
    parent = link;  // a serial chain: each joint's parent is the previous joint's child
  }
}

}  // namespace sim
