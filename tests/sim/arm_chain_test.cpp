// sim::ArmChain, the public plain-data chain of a URDF arm: its forward kinematics (sim::armLinkPoses) give
// the link frames the Bullet multibody reports, for every committed arm over random joint configurations.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>

#include "common/random.hpp"
#include "sim_test_support.hpp"

namespace {

struct PoseGap {
  double m = 0, rad = 0;
};

PoseGap chainGap(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return {(a.translation() - b.translation()).norm(),
          Eigen::AngleAxisd(Eigen::Quaterniond(a.linear().transpose() * b.linear())).angle()};
}

}  // namespace

TEST_CASE("an arm's chain poses its links as the multibody does, over random joint configurations") {
  for (const std::string robot : {"cobot6", "arm7", "ur5_mesh"}) {
    INFO(robot);
    sim::World world(sim_test::pegRing({"robot=robots/" + robot + ".json"}), 1);
    const sim::ArmChain chain = world.armChain();
    const std::vector<std::string> names = world.bodyNames();
    const std::size_t first_link = names.size() - chain.joints.size();
    REQUIRE(chain.base == names[1]);  // the arm's base is the static body after the table
    int moving = 0;
    for (std::size_t i = 0; i < chain.joints.size(); ++i) {
      CHECK(chain.joints[i].child == names[first_link + i]);
      CHECK(chain.joints[i].parent == (i == 0 ? chain.base : chain.joints[i - 1].child));
      if (chain.joints[i].index < 0) continue;
      CHECK(chain.joints[i].index == moving);
      ++moving;
    }
    REQUIRE(moving == world.jointPositions().size());

    common::Random rng(7);
    std::vector<Eigen::Isometry3d> truth, fk;
    PoseGap worst;
    for (int draw = 0; draw < 100; ++draw) {
      Eigen::VectorXd q(moving);
      for (int j = 0; j < moving; ++j) q[j] = rng.uniform(-3.1, 3.1);
      world.resetJointPositions(q);
      world.bodyPoses(truth);
      sim::armLinkPoses(chain, world.jointPositions(), fk);
      const PoseGap base = chainGap(chain.base_pose, truth[1]);
      worst = {std::max(worst.m, base.m), std::max(worst.rad, base.rad)};
      for (std::size_t i = 0; i < fk.size(); ++i) {
        const PoseGap g = chainGap(fk[i], truth[first_link + i]);
        worst = {std::max(worst.m, g.m), std::max(worst.rad, g.rad)};
      }
    }
    INFO("worst gap " << worst.m << " m, " << worst.rad << " rad");
    CHECK(worst.m <= 1e-9);
    CHECK(worst.rad <= 1e-9);
  }
}

TEST_CASE("the free flange has no arm chain") {
  const sim::World world(sim_test::pegRing(), 1);
  CHECK(world.armChain().joints.empty());
  Eigen::VectorXd q(3);
  world.jointPositions(q);
  CHECK(q.size() == 0);
}
