// What a recorded peg-ring trial holds per frame (see tasks/recording/trial_recording.hpp for the file).
#include "tasks/peg_ring/context.hpp"

namespace tasks::peg_ring {
namespace {

void putPose(float* out, const Eigen::Isometry3d& pose) {
  const Eigen::Quaterniond q(pose.linear());
  const Eigen::Vector3d& p = pose.translation();
  const double v[7] = {p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w()};
  for (int i = 0; i < 7; ++i) out[i] = static_cast<float>(v[i]);
}

}  // namespace

std::vector<RecordChannel> PegRingContext::recordChannels(const sim::World& world) {
  // Bodies that never move (the table, an arm's base) are posed in the header. Every other body's pose is
  // x y z qx qy qz qw.
  std::vector<RecordChannel> channels;
  const std::vector<std::string> names = world.bodyNames();
  for (std::size_t i = world.staticBodyCount(); i < names.size(); ++i) channels.push_back({"pose:" + names[i], 7});
  // The actual flange is "pose:flange" (free flange: the body's centre; the mount face, the sensor frame, is
  // half its height below along its −z) or the arm's flange link: not stored twice, so that a 20-attempt
  // insertion stays under 200 kB.
  channels.push_back({"flange_commanded", 7});  ///< the impedance set point (mount face)
  channels.push_back({"wrench_true", 6});       ///< noise-free, unfiltered, tared (sensor frame)
  channels.push_back({"wrench_measured", 6});   ///< what the robot reads (noise, filter, drift)
  channels.push_back({"skill", 1});             ///< 0 none, 1 transfer, 2 descend, 3 retract
  channels.push_back({"dmp_set_point", 3});     ///< the DMP's tip set point (m)
  return channels;
}

void PegRingContext::recordFrame() {
  float* f = recorder_->addFrame(now());
  world_->bodyPoses(body_poses_);
  float* out = f + 2;
  for (std::size_t i = world_->staticBodyCount(); i < body_poses_.size(); ++i, out += 7) putPose(out, body_poses_[i]);
  putPose(out, world_->commandedFlangePose());
  out += 7;
  const Wrench truth = world_->trueSensorWrench();
  for (int i = 0; i < 6; ++i) out[i] = static_cast<float>(truth[i]);
  for (int i = 0; i < 6; ++i) out[6 + i] = static_cast<float>(wrench_[i]);
  out += 12;
  out[0] = static_cast<float>(motion_.active() ? active_skill_ : 0);
  for (int i = 0; i < 3; ++i) out[1 + i] = static_cast<float>(motion_.setPoint()[i]);
  contact_forces_.clear();
  world_->appendContactForces(contact_forces_);
  for (const auto& c : contact_forces_) recorder_->addContact(c.position_m.data(), c.force_n.data());
}

}  // namespace tasks::peg_ring
