// An arm's recording stores joint positions and, in its header, the chain (tasks::armChainJson): the
// header's chain alone, read back from the file's JSON by the forward kinematics written here, turns the
// joint positions into the link frames sim::World reports, for random configurations of every committed arm
// and frame by frame over a recorded motion in contact.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <map>

#include "common/random.hpp"
#include "sim/world.hpp"
#include "support/paths.hpp"
#include "tasks/recording/scene.hpp"
#include "tasks/recording/trial_files.hpp"
#include "tasks/recording/trial_recording.hpp"

namespace {

sim::WorldSpec recArmWorld(const std::string& robot) {
  return sim::loadWorldSpec(test_support::sourcePath("worlds/peg_ring.json"), {"robot=robots/" + robot + ".json"});
}

Eigen::Isometry3d recPose(const common::Json& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() << p[0].get<double>(), p[1].get<double>(), p[2].get<double>();
  t.linear() = Eigen::Quaterniond(p[6].get<double>(), p[3].get<double>(), p[4].get<double>(), p[5].get<double>())
                   .toRotationMatrix();
  return t;
}

// The chain's own rule: child = parent · origin · (rotation by q about axis | translation by q·axis).
std::map<std::string, Eigen::Isometry3d> recChainPoses(const common::Json& chain, const std::vector<double>& q) {
  std::map<std::string, Eigen::Isometry3d> at{{chain.at("base").get<std::string>(), recPose(chain.at("base_pose"))}};
  for (const auto& j : chain.at("joints")) {
    Eigen::Isometry3d child = at.at(j.at("parent").get<std::string>()) * recPose(j.at("origin"));
    const Eigen::Vector3d axis(j.at("axis")[0].get<double>(), j.at("axis")[1].get<double>(),
                               j.at("axis")[2].get<double>());
    const int index = j.at("index").get<int>();
    const std::string type = j.at("type").get<std::string>();
    if (type == "revolute") child.rotate(Eigen::AngleAxisd(q.at(static_cast<std::size_t>(index)), axis));
    if (type == "prismatic") child.translate(q.at(static_cast<std::size_t>(index)) * axis);
    at[j.at("child").get<std::string>()] = child;
  }
  return at;
}

struct RecGap {
  double m = 0, rad = 0;
  void add(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
    m = std::max(m, (a.translation() - b.translation()).norm());
    rad = std::max(rad, Eigen::AngleAxisd(Eigen::Quaterniond(a.linear().transpose() * b.linear())).angle());
  }
};

// The world's link frames against the chain's, by body name.
void addLinkGaps(const sim::World& world, const std::map<std::string, Eigen::Isometry3d>& fk, RecGap& gap) {
  std::vector<Eigen::Isometry3d> poses;
  world.bodyPoses(poses);
  const std::vector<std::string> names = world.bodyNames();
  std::size_t links = 0;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i].rfind("link:", 0) != 0) continue;
    gap.add(fk.at(names[i]), poses[i]);
    ++links;
  }
  CHECK(links == fk.size());
}

std::vector<double> recStd(const Eigen::VectorXd& q) { return {q.data(), q.data() + q.size()}; }

}  // namespace

TEST_CASE("the recording header's chain poses every arm's links as the world does, over random configurations") {
  for (const std::string robot : {"cobot6", "arm7", "ur5_mesh"}) {
    INFO(robot);
    sim::World world(recArmWorld(robot), 1);
    // Through the file's JSON text, as a viewer reads it.
    const common::Json chain = common::Json::parse(tasks::armChainJson(world).dump());
    common::Random rng(11);
    RecGap gap;
    for (int draw = 0; draw < 100; ++draw) {
      Eigen::VectorXd q(world.jointPositions().size());
      for (Eigen::Index j = 0; j < q.size(); ++j) q[j] = rng.uniform(-3.1, 3.1);
      world.resetJointPositions(q);
      addLinkGaps(world, recChainPoses(chain, recStd(world.jointPositions())), gap);
    }
    INFO("worst gap " << gap.m << " m, " << gap.rad << " rad");
    CHECK(gap.m <= 1e-9);
    CHECK(gap.rad <= 1e-9);
  }
}

TEST_CASE("a recorded arm motion in contact: joint positions per frame, the chain gives the world's link frames") {
  sim::World world(recArmWorld("cobot6"), 1);
  const std::vector<tasks::RecordChannel> channels = tasks::bodyPoseChannels(world);
  for (const auto& c : channels) CHECK(c.name.rfind("pose:link:", 0) != 0);
  tasks::TrialRecorder recorder(100, channels, 2);
  tasks::BodyPoseScratch scratch;
  // The peg goes 3 cm sideways and 5.5 cm down, onto the ring's top face (about 25 N at the end): the joints
  // move, and the contact pushes back.
  const Eigen::Isometry3d start = world.flangePose();
  std::vector<Eigen::VectorXd> joints;
  std::vector<std::map<std::string, Eigen::Isometry3d>> link_frames;
  std::vector<Eigen::Isometry3d> poses;
  const std::vector<std::string> names = world.bodyNames();
  while (world.time_s() < 1.5) {
    const double s = std::min(1.0, world.time_s() / 1.2);
    Eigen::Isometry3d target = start;
    target.translation() += Eigen::Vector3d(0.03 * s, 0.01 * s, -0.055 * s);
    world.commandFlangePose(target);
    world.step();
    if (!recorder.due(world.time_s())) continue;
    tasks::putBodyPoses(world, scratch, recorder.addFrame(world.time_s()) + 2);
    joints.push_back(world.jointPositions());
    world.bodyPoses(poses);
    std::map<std::string, Eigen::Isometry3d> frames;
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i].rfind("link:", 0) == 0) frames[names[i]] = poses[i];
    link_frames.push_back(frames);
  }
  common::Json header = {{"task", "test"}, {"bodies", tasks::sceneJson(world)}};
  tasks::addArmChain(header, world);
  const tasks::TrialRecording rec = tasks::decodeTrialRecording(recorder.encode(header), "mem");
  REQUIRE(rec.frame_count == joints.size());
  const common::Json& chain = rec.header.at("chain");
  const int at = rec.offset(chain.at("channel").get<std::string>());
  const auto dof = static_cast<std::size_t>(joints[0].size());
  RecGap exact, stored;
  double travel_rad = 0;
  bool float_joints = true;
  for (std::size_t k = 0; k < rec.frame_count; ++k) {
    const float* f = rec.frames.data() + k * static_cast<std::size_t>(rec.stride) + at;
    std::vector<double> q_stored(f, f + dof);
    for (std::size_t j = 0; j < dof; ++j)
      float_joints = float_joints && f[j] == static_cast<float>(joints[k][static_cast<Eigen::Index>(j)]);
    travel_rad = std::max(travel_rad, (joints[k] - joints[0]).cwiseAbs().maxCoeff());
    const auto fk = recChainPoses(chain, recStd(joints[k])), fk_stored = recChainPoses(chain, q_stored);
    for (const auto& [name, frame] : link_frames[k]) {
      if (name == chain.at("base").get<std::string>()) continue;
      exact.add(fk.at(name), frame);
      stored.add(fk_stored.at(name), frame);
    }
  }
  INFO("joint travel " << travel_rad << " rad; from the world's joint positions: " << exact.m << " m, " << exact.rad
                       << " rad; from the stored float32 ones: " << stored.m << " m, " << stored.rad << " rad");
  CHECK(travel_rad > 0.02);
  CHECK(float_joints);  // the frame holds the world's joint positions, rounded to float32
  CHECK(exact.m <= 1e-9);
  CHECK(exact.rad <= 1e-9);
  // float32 joint angles: about 1e-7 rad each, a few tenths of a micrometre at the flange.
  CHECK(stored.m <= 5e-6);
  CHECK(stored.rad <= 5e-6);
}
