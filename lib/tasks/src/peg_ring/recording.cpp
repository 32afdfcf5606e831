// What a recorded peg-ring trial holds per frame (see tasks/recording/trial_recording.hpp for the file).
#include "tasks/peg_ring/context.hpp"
#include "tasks/recording/trial_files.hpp"

namespace tasks::peg_ring {

std::vector<RecordChannel> PegRingContext::recordChannels(const sim::World& world) {
  // Bodies that never move (the table, an arm's base) are posed in the header. Every other body's pose is
  // x y z qx qy qz qw, except an arm's links: the joint positions and the header's chain give them.
  std::vector<RecordChannel> channels = bodyPoseChannels(world);
  // The actual flange is "pose:flange" (free flange: the body's centre; the mount face, the sensor frame, is
  // half its height below along its −z) or the arm's flange link (from the joint positions): not stored
  // twice, so that a 20-attempt insertion stays under 200 kB.
  channels.push_back({"flange_commanded", 7});  ///< the impedance set point (mount face)
  channels.push_back({"wrench_true", 6});       ///< noise-free, unfiltered, tared (sensor frame)
  channels.push_back({"wrench_measured", 6});   ///< what the robot reads (noise, filter, drift)
  channels.push_back({"skill", 1});             ///< 0 none, 1 transfer, 2 descend, 3 retract
  channels.push_back({"dmp_set_point", 3});     ///< the DMP's tip set point (m)
  return channels;
}

void PegRingContext::recordFrame() {
  float* f = recorder_->addFrame(now());
  float* out = putPose(putBodyPoses(*world_, body_poses_, f + 2), world_->commandedFlangePose());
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
