#pragma once
// An arm's serial chain as plain data: what turns the joint positions of World::jointPositions() into the
// link frames World::bodyPoses() reports, so that a recording or a viewer can store joint positions alone
// and pose the links itself. No Bullet or KDL type.
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace sim {

/// The joint from one link of the chain to the next: child frame = parent frame · origin · motion(q), where
/// motion is a rotation by q about `axis` (revolute; a URDF continuous joint too), a translation by q·axis
/// (prismatic) or nothing (fixed).
struct ArmJoint {
  enum class Type { fixed, revolute, prismatic };
  std::string name;    ///< the URDF joint's
  std::string parent;  ///< body name ("link:<URDF link>", as World::bodyNames()) of the parent link
  std::string child;   ///< body name of the child link
  Type type = Type::fixed;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  ///< child frame in the parent frame at q = 0
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();           ///< unit, child frame
  int index = -1;  ///< the joint's entry in World::jointPositions(); -1 when fixed
};

struct ArmChain {
  std::string base;                                             ///< body name of the base link
  Eigen::Isometry3d base_pose = Eigen::Isometry3d::Identity();  ///< the base link frame, world
  std::vector<ArmJoint> joints;  ///< outwards from the base: joints[i].child is the chain's i-th moving body
};

/// Forward kinematics: out[i] is the world frame of chain.joints[i].child at joint positions q (out is
/// resized once, then allocation-free). Throws std::invalid_argument when q is too short for an index.
void armLinkPoses(const ArmChain& chain, const Eigen::VectorXd& q, std::vector<Eigen::Isometry3d>& out);

}  // namespace sim
