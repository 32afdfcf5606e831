#pragma once
// What every task's recorder shares: the moving bodies' pose channels, the tree and its tick trace in the
// header, and the two files of a kept trial beside the run log.
#include <string>
#include <vector>

#include "bt/trace.hpp"
#include "bt/tree.hpp"
#include "common/json_file.hpp"
#include "sim/world.hpp"
#include "tasks/recording/trial_recording.hpp"

namespace tasks {

/// "pose:<body>" (x y z qx qy qz qw) for each body of `world` after its static ones, in bodyNames() order,
/// except an arm's links: their poses follow from the joint positions, so a robot world has one channel
/// "joint_positions" (rad or m, World::jointPositions() order) instead, and the header its chain
/// (armChainJson).
std::vector<RecordChannel> bodyPoseChannels(const sim::World& world);

/// What putBodyPoses reuses from frame to frame (sized on the first frame, then allocation-free).
struct BodyPoseScratch {
  std::vector<Eigen::Isometry3d> poses;
  Eigen::VectorXd joint_positions;
  std::size_t arm_links = 0;  ///< the "link:" bodies bodyPoses() ends with (the base excepted)
  bool sized = false;
};
/// Writes the values of those channels at `out`; returns the float after them.
float* putBodyPoses(const sim::World& world, BodyPoseScratch& scratch, float* out);
/// Writes x y z qx qy qz qw at `out`; returns out + 7.
float* putPose(float* out, const Eigen::Isometry3d& pose);

/// {"main_tree_id", "nodes": [{"uid", "parent", "name", "id", "category"}], "transitions": [[t_s, uid, to]]}.
common::Json treeRecordingJson(const bt::Tree& tree, const bt::TickTrace& trace);

/// runs/<run_id>.i<NNN>.btlog, then .rec, beside the run log `log_path` (each written atomically).
void writeTrialFiles(const std::string& log_path, const std::string& run_id, int insertion, const std::string& rec,
                     const std::string& btlog);

}  // namespace tasks
