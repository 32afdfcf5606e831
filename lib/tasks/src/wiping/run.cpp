#include "tasks/wiping/run.hpp"

#include <chrono>
#include <cmath>
#include <sstream>

#include "bt/btlog.hpp"
#include "bt/factory.hpp"
#include "bt/trace.hpp"
#include "sim/world.hpp"
#include "tasks/recording/scene.hpp"
#include "tasks/recording/trial_files.hpp"
#include "tasks/wiping/nodes.hpp"

namespace tasks::wiping {
namespace {

SceneGeometry sceneOf(const sim::WorldSpec& w) {
  SceneGeometry g;
  g.table_top_z_m = w.table.top_z_m;
  g.table_min_m = w.table.center_m - 0.5 * w.table.size_m.head<2>();
  g.table_max_m = w.table.center_m + 0.5 * w.table.size_m.head<2>();
  g.pad_width_m = w.tool.size_m.x();
  g.pad_depth_m = w.tool.size_m.y();
  g.part_size_m = w.parts ? w.parts->size_m.head<2>().maxCoeff() : 0.0;
  return g;
}

/// Fires each drag once, when its stroke is pressing and has covered its share of the length.
class DragScheduler {
 public:
  explicit DragScheduler(const std::vector<DragSpec>& drags) : drags_(drags), fired_(drags.size(), false) {}
  void poll(const WipingController& c, sim::World& world, std::vector<DisturbanceWindow>& windows) {
    for (std::size_t i = 0; i < drags_.size(); ++i) {
      const DragSpec& d = drags_[i];
      if (fired_[i] || c.stats().strokes_started != d.stroke || !c.strokePressing() || c.strokeProgress() < d.progress)
        continue;
      sim::Disturbance dist;
      dist.kind = sim::Disturbance::Kind::drag;
      dist.start_s = world.time_s();
      dist.duration_s = d.duration_s;
      dist.displacement_m = d.displacement_m;
      dist.drag_stiffness_n_per_m = d.stiffness_n_per_m;
      world.addDisturbance(dist);
      windows.push_back({dist.start_s, dist.duration_s, d.displacement_m});
      fired_[i] = true;
    }
  }

 private:
  const std::vector<DragSpec>& drags_;
  std::vector<bool> fired_;
};

/// One camera frame's detections, compact: [x_mm, y_mm, matched part (−1 false), error_mm] each, to 0.1 mm.
common::Json detectionRecord(const DetectionFrame& frame, const FrameScore& score) {
  auto mm = [](double m) { return std::round(m * 1e4) / 10.0; };
  common::Json parts = common::Json::array();
  for (std::size_t i = 0; i < frame.parts.size(); ++i) {
    const auto& p = frame.parts[i].position_m;
    const auto& m = score.matches[i];
    parts.push_back({mm(p.x()), mm(p.y()), m.part, m.part >= 0 ? mm(m.error_m) : -1.0});
  }
  return {{"record", "detections"}, {"frame", frame.frame}, {"t_s", frame.stamp_s},
          {"visible", score.visible}, {"matched", score.matched}, {"missed", score.missed},
          {"false_blobs", score.false_blobs}, {"occluded", score.occluded}, {"detections", parts}};
}

std::vector<RecordChannel> recordChannels(const sim::World& world) {
  std::vector<RecordChannel> channels = bodyPoseChannels(world);
  channels.push_back({"flange_commanded", 7});  ///< the impedance set point (mount face)
  channels.push_back({"wrench_true", 6});       ///< noise-free, unfiltered, tared (sensor frame)
  channels.push_back({"wrench_measured", 6});   ///< what the controller reads
  channels.push_back({"skill", 1});             ///< 0 holding, 1 transfer, 2 leave / back to the track, 3 stroke
  return channels;
}

/// One frame of a recorded run: poses, set point, wrenches, active skill, the contacts of the last step.
void recordFrame(TrialRecorder& recorder, const sim::World& world, const WipingController& controller,
                 BodyPoseScratch& poses, std::vector<sim::ContactForce>& contacts) {
  float* out = putPose(putBodyPoses(world, poses, recorder.addFrame(world.time_s()) + 2), world.commandedFlangePose());
  const sim::Wrench truth = world.trueSensorWrench(), measured = world.sensorWrench();
  for (int i = 0; i < 6; ++i) out[i] = static_cast<float>(truth[i]);
  for (int i = 0; i < 6; ++i) out[6 + i] = static_cast<float>(measured[i]);
  out[12] = static_cast<float>(controller.activeSkill());
  contacts.clear();
  world.appendContactForces(contacts);
  for (const auto& c : contacts) recorder.addContact(c.position_m.data(), c.force_n.data());
}

common::Json points(const std::vector<Eigen::Vector3d>& ps) {
  common::Json out = common::Json::array();
  for (const auto& p : ps) out.push_back({p.x(), p.y(), p.z()});
  return out;
}

}  // namespace

WipingRunResult runWipingTrial(const WipingSpec& spec, std::uint64_t seed, const WipingTrialOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const Skills& skills = spec.skills;  // loaded once, with the world, when the batch was planned
  const sim::WorldSpec& world_spec = spec.world;
  sim::World world(world_spec, seed);
  WipingSetup setup;
  setup.motion = spec.motion;
  setup.force = spec.force;
  setup.recovery = spec.recovery;
  setup.frame = SweepFrame::fromCleaning(spec.cleaning);
  setup.scene = sceneOf(world_spec);
  setup.skill1 = &skills.s1;
  setup.skill2 = &skills.s2;
  setup.skill3 = &skills.s3;

  // The pad starts across the sweep, where the world puts the flange.
  Eigen::Isometry3d start = Eigen::Isometry3d::Identity();
  setup.pad_yaw_rad = padYawFor(setup.frame, world);
  start.linear() = Eigen::AngleAxisd(setup.pad_yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  start.translation() = world_spec.flange.start_position_m;
  world.resetFlange(start);

  WipingController controller(setup, world);
  WipingRunResult result;
  result.seed = seed;
  result.parts_initial_m = world.groundTruth().positions("part");
  PartPerception perception(spec.perception, world_spec, setup.scene, options.corrupt_truth);
  auto perceive = [&] {
    if (!perception.update(world) || spec.perception.source != PerceptionSource::camera || !spec.log_detections) return;
    result.detection_lines.push_back(detectionRecord(perception.lastFrame(), perception.lastScore()).dump());
  };
  perceive();
  WipingContext context{&controller, &perception.parts_m(), spec.cleaning};
  bt::Factory factory;
  registerWipingNodes(factory, &context);
  bt::Tree tree = factory.createTreeFromFile(spec.header.tree_path);
  tree.setClock([&world] { return world.time_s(); });
  bt::TickTrace trace(tree, 1 << 16);
  if (options.record_rate_hz > 0)
    result.recorder = std::make_shared<TrialRecorder>(options.record_rate_hz, recordChannels(world), spec.max_sim_time_s);
  BodyPoseScratch poses;
  std::vector<sim::ContactForce> contacts;
  auto record = [&] {
    if (result.recorder && result.recorder->due(world.time_s())) recordFrame(*result.recorder, world, controller, poses, contacts);
  };
  record();

  DragScheduler drags(spec.disturbances);
  const double dt = world_spec.dt_s;
  double next_sample_s = 0;
  result.path.reserve(static_cast<std::size_t>(spec.max_sim_time_s / spec.path_sample_period_s) + 2);
  auto disturbed = [&](double t) {
    for (const auto& w : result.disturbances)
      if (t >= w.start_s && t < w.start_s + w.duration_s) return true;
    return false;
  };
  auto advance = [&](double t_next_s) {
    while (world.time_s() < t_next_s - 0.5 * dt) {
      drags.poll(controller, world, result.disturbances);
      controller.setDisturbed(disturbed(world.time_s()));
      controller.step();
      world.step();
      record();
      if (spec.perception.source == PerceptionSource::camera) perceive();
      if (world.time_s() + 1e-12 >= next_sample_s) {
        result.path.push_back({world.time_s(), controller.padPosition_m(), controller.activeSkill(),
                               disturbed(world.time_s()), controller.trueNormalForce_n()});
        next_sample_s += spec.path_sample_period_s;
      }
    }
    if (spec.perception.source == PerceptionSource::oracle) perceive();
  };
  bt::Status status = bt::Status::Idle;
  try {
    status = tree.tickWhileRunning(1.0 / spec.header.bt_rate_hz, advance, spec.max_sim_time_s);
    result.tree_status = status == bt::Status::Running ? "TIMEOUT" : bt::toString(status);
  } catch (const sim::PhysicsError& e) {
    tree.haltTree();
    result.tree_status = "ERROR";
    result.error = e.what();
  }
  result.parts_final_m = world.groundTruth().positions("part");
  result.parts = static_cast<int>(result.parts_final_m.size());
  result.parts_in_zone = partsInEndZone(setup.frame, setup.scene, result.parts_final_m);
  result.success = status == bt::Status::Success && result.parts_in_zone == result.parts;
  result.sim_time_s = world.time_s();
  result.steps = world.stepCount();
  result.stats = controller.stats();
  result.detection = perception.stats();
  result.layout_detection = perception.layoutStats();
  result.camera_wall_s = world.cameraWall_s();
  if (result.recorder) {
    result.recording_header = {{"task", "wiping"},
                               {"experiment", spec.header.name},
                               {"seed", seed},
                               {"policy", ""},
                               {"insertion", 0},
                               {"bodies", sceneJson(world)},
                               {"sensor_frame", sensorFrameJson(world)},
                               {"thresholds", {{"contact_force_n", spec.force.contact_force_n},
                                               {"contact_threshold_n", spec.force.contact_threshold_n}}},
                               {"trial", {{"attempts", result.stats.strokes_started},
                                          {"success", result.success},
                                          {"tree_status", result.tree_status},
                                          {"parts", result.parts},
                                          {"parts_in_zone", result.parts_in_zone},
                                          {"parts_initial_m", points(result.parts_initial_m)},
                                          {"parts_final_m", points(result.parts_final_m)}}},
                               {"tree", treeRecordingJson(tree, trace)}};
    addArmChain(result.recording_header, world);
    result.btlog = bt::encodeBtLog(tree, trace.transitions(), 0);
  }
  std::ostringstream lines;
  if (spec.log_tick_trace) trace.writeJsonLines(lines);
  std::istringstream in(lines.str());
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) result.trace_lines.push_back(line);
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace tasks::wiping
