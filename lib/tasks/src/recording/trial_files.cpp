#include "tasks/recording/trial_files.hpp"

#include <cstdio>
#include <filesystem>

#include "common/atomic_file.hpp"

namespace tasks {

namespace {

bool isArmLink(const std::string& name) { return name.rfind("link:", 0) == 0; }

}  // namespace

std::vector<RecordChannel> bodyPoseChannels(const sim::World& world) {
  std::vector<RecordChannel> channels;
  const std::vector<std::string> names = world.bodyNames();
  for (std::size_t i = world.staticBodyCount(); i < names.size(); ++i)
    if (!isArmLink(names[i])) channels.push_back({"pose:" + names[i], 7});
  const auto dof = static_cast<int>(world.jointPositions().size());
  if (dof > 0) channels.push_back({"joint_positions", dof});
  return channels;
}

float* putPose(float* out, const Eigen::Isometry3d& pose) {
  const Eigen::Quaterniond q(pose.linear());
  const Eigen::Vector3d& p = pose.translation();
  const double v[7] = {p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w()};
  for (int i = 0; i < 7; ++i) out[i] = static_cast<float>(v[i]);
  return out + 7;
}

float* putBodyPoses(const sim::World& world, BodyPoseScratch& scratch, float* out) {
  if (!scratch.sized) {
    const std::vector<std::string> names = world.bodyNames();
    scratch.arm_links = 0;
    for (std::size_t i = world.staticBodyCount(); i < names.size(); ++i)
      scratch.arm_links += isArmLink(names[i]) ? 1 : 0;
    scratch.sized = true;
  }
  world.bodyPoses(scratch.poses);
  for (std::size_t i = world.staticBodyCount(); i + scratch.arm_links < scratch.poses.size(); ++i)
    out = putPose(out, scratch.poses[i]);
  world.jointPositions(scratch.joint_positions);
  for (Eigen::Index i = 0; i < scratch.joint_positions.size(); ++i)
    *out++ = static_cast<float>(scratch.joint_positions[i]);
  return out;
}

common::Json treeRecordingJson(const bt::Tree& tree, const bt::TickTrace& trace) {
  common::Json nodes = common::Json::array();
  std::vector<int> parent(tree.nodes().size(), -1);
  for (const bt::Node* n : tree.nodes())
    for (const bt::Node* c : n->children()) parent[static_cast<std::size_t>(c->uid())] = n->uid();
  for (const bt::Node* n : tree.nodes())
    nodes.push_back({{"uid", n->uid()}, {"parent", parent[static_cast<std::size_t>(n->uid())]}, {"name", n->name()},
                     {"id", n->registrationId()}, {"category", bt::toString(n->category())}});
  common::Json transitions = common::Json::array();
  for (const bt::Transition& t : trace.transitions()) transitions.push_back({t.t_s, t.uid, static_cast<int>(t.to)});
  return {{"main_tree_id", tree.mainTreeId()}, {"nodes", nodes}, {"transitions", transitions}};
}

void writeTrialFiles(const std::string& log_path, const std::string& run_id, int insertion, const std::string& rec,
                     const std::string& btlog) {
  char suffix[32];
  std::snprintf(suffix, sizeof suffix, ".i%03d.", insertion);
  const std::string base = (std::filesystem::path(log_path).parent_path() / (run_id + suffix)).string();
  common::writeFileAtomic(base + "btlog", btlog);
  common::writeFileAtomic(base + "rec", rec);
}

}  // namespace tasks
