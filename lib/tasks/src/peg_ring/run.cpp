#include "tasks/peg_ring/run.hpp"

#include <cmath>

#include "bt/btlog.hpp"
#include "bt/factory.hpp"
#include "bt/trace.hpp"
#include "common/random.hpp"
#include "sim/world.hpp"
#include "tasks/peg_ring/context.hpp"
#include "tasks/peg_ring/nodes.hpp"
#include "tasks/peg_ring/record_json.hpp"
#include "tasks/peg_ring/ring_truth.hpp"
#include "tasks/recording/scene.hpp"
#include "tasks/recording/trial_files.hpp"

namespace tasks::peg_ring {
namespace {

constexpr std::uint64_t kPolicyStream = 1, kCalibrationStream = 2, kCalibrationGraspStream = 3,
                        kCalibrationRobotStream = 4, kTrialWorldStream = 1000000, kTrialOffsetStream = 2000000,
                        kTrialGraspStream = 3000000, kTrialRobotStream = 4000000;

// One guarded descent at `xy` in a fresh world, outside the tree: the calibration's measurement.
Wrench calibrationDescent(PegRingContext& ctx, const sim::WorldSpec& world_spec, std::uint64_t world_seed,
                          std::uint64_t robot_seed, const Eigen::Vector2d& xy, int steps_per_tick, RunHeader& header) {
  ctx.setWorld(std::make_unique<sim::World>(world_spec, world_seed));
  ctx.beginTrial(nullptr, robot_seed);
  ctx.resetAbove(xy);
  ctx.setTarget(xy);
  ctx.startDescent();
  const long long steps0 = ctx.steps();
  while (ctx.updateDescent() == DescentState::Running)
    for (int s = 0; s < steps_per_tick; ++s) ctx.physicsStep();
  ctx.stopMotion();
  header.calibration_steps += ctx.steps() - steps0;
  header.calibration_sim_time_s += ctx.now();
  ctx.endTrial();
  return ctx.decisionWrench();
}

// The header of a recorded trial: the scene, the run's setup, the trial's record and its tick trace.
common::Json recordingHeader(const PegRingSpec& spec, const RunHeader& run, const sim::World& world,
                             const bt::Tree& tree, const bt::TickTrace& trace, const TrialRecord& rec) {
  common::Json header = {{"task", "peg_ring"},
                         {"experiment", run.experiment},
                         {"group", run.group},
                         {"run_id", run.run_id},
                         {"seed", run.seed},
                         {"policy", run.policy},
                         {"insertion", rec.insertion},
                         {"bodies", sceneJson(world)},
                         {"sensor_frame", sensorFrameJson(world)},
                         {"thresholds",
                          {{"contact_threshold_n", spec.sensing.contact_threshold_n},
                           {"success_threshold_n", spec.sensing.success_threshold_n},
                           {"torque_length_m", spec.sensing.torque_length_m}}},
                         {"run_header", toJson(run)},
                         {"trial", toJson(rec)},
                         {"tree", treeRecordingJson(tree, trace)}};
  addArmChain(header, world);
  return header;
}

Eigen::Vector2d trueCentre(const sim::GroundTruth& truth) { return truth.pose("ring").translation().head<2>(); }

void applyDisturbances(PegRingContext& ctx, const PegRingSpec& spec, const sim::WorldSpec& world_spec,
                       std::uint64_t world_seed, int insertion, int attempt, TrialRecord& rec) {
  for (const auto& d : spec.disturbances) {
    if (d.type == DisturbanceSpec::Type::SensorDrift) continue;  // continuous, applied by the context
    if (insertion < d.first || (insertion - d.first) % d.every != 0 || attempt != d.attempt) continue;
    if (d.type == DisturbanceSpec::Type::FlangePush) {
      sim::Disturbance push;
      push.start_s = ctx.world().time_s() + d.start_s;
      push.duration_s = d.duration_s;
      push.force_n = d.force_n;
      ctx.world().addDisturbance(push);
      rec.disturbances.push_back({"flange_push", attempt, ctx.now() + d.start_s, d.force_n});
    } else {
      // The ring is knocked while the peg is up: rebuild the scene with the ring displaced and the flange
      // where it was. (lib/sim has no API to move a body of a live world; at rest the two are the same.)
      sim::WorldSpec bumped = world_spec;
      bumped.ring->position_m += d.displacement_m.head<2>();
      const Eigen::Isometry3d flange = ctx.world().flangePose();
      ctx.setWorld(std::make_unique<sim::World>(bumped, world_seed));
      ctx.world().resetFlange(flange);
      rec.disturbances.push_back({"ring_bump", attempt, ctx.now(), d.displacement_m});
    }
  }
}

}  // namespace

Grasp sampleGrasp(const RobotErrorSpec& spec, std::uint64_t seed) {
  common::Random rng(seed);
  const Eigen::Vector2d offset = rng.inDisk(spec.grasp_offset_m);
  const double tilt = spec.grasp_tilt_rad * rng.uniform();
  return {offset, tilt * rng.unitCircle()};
}

Eigen::Vector2d sampleInitialOffset(const InitialOffsetSpec& spec, std::uint64_t seed) {
  common::Random rng(seed);
  const double a = spec.min_radius_m, b = spec.max_radius_m;
  const double u = rng.uniform();
  const double r = spec.density == "radius" ? a + (b - a) * u : std::sqrt(a * a + (b * b - a * a) * u);
  return r * rng.unitCircle();
}

RunTotals runPegRing(const PegRingSpec& spec, const std::string& group, std::uint64_t seed,
                     const RunCallbacks& callbacks) {
  const sim::WorldSpec& world_spec = spec.world;  // parsed once, with the skills, when the batch was planned
  const int steps_per_tick = stepsPerTick(spec.header, world_spec);
  // Only `oracle` is handed the ground truth (the ring's true centre in the trial's current world).
  PegRingContext* live = nullptr;
  // One world of the calibration's seed, never stepped, tells what the setup knows: the tool transform of the
  // tool description (the tip in the sensor frame, for the input maps that move the wrench to the tip), the
  // hole's centre the operator teaches, and the bodies a recording draws.
  const std::uint64_t cal_seed = common::mixSeed(seed, kCalibrationStream);
  const sim::World setup_world(world_spec, cal_seed);
  PolicySpec policy_spec = spec.policy;
  policy_spec.tool_tip_in_sensor_m = setup_world.flangeToToolTip().translation();
  policy_spec.run_seed = seed;
  auto policy = makePolicy(policy_spec, common::mixSeed(seed, kPolicyStream), [&live, &callbacks] {
    sim::GroundTruth truth = live->world().groundTruth();
    if (callbacks.corrupt_policy_truth) callbacks.corrupt_policy_truth(truth);
    return trueCentre(truth);
  });
  PegRingContext ctx(spec, world_spec, spec.skills, *policy);
  live = &ctx;
  bt::Factory factory;
  registerPegRingNodes(factory, &ctx);
  bt::Tree tree = factory.createTreeFromFile(spec.header.tree_path);
  tree.setClock([&ctx] { return ctx.now(); });

  RunHeader header;
  header.experiment = spec.header.name;
  header.group = group;
  header.seed = seed;
  header.run_id = runId(group, seed);
  header.policy = policyTypeName(spec.policy.type);

  // Setup: f_d at the true centre, then the K probes (the paper's Fig. 12 blue points).
  const Eigen::Vector2d centre = trueCentre(setup_world.groundTruth());
  header.calibration_grasp = sampleGrasp(spec.robot, common::mixSeed(seed, kCalibrationGraspStream));
  ctx.setGrasp(header.calibration_grasp);
  const std::uint64_t cal_robot_seed = common::mixSeed(seed, kCalibrationRobotStream);
  std::uint64_t probe = 0;
  header.success_wrench =
      calibrationDescent(ctx, world_spec, cal_seed, common::mixSeed(cal_robot_seed, probe++), centre, steps_per_tick, header);
  ctx.setSuccessWrench(header.success_wrench);
  std::vector<LabelledSample> samples;
  const int K = spec.policy.calibration_directions;
  for (int k = 0; k < K; ++k) {
    const double a = 2 * M_PI * k / K;
    const Eigen::Vector2d offset = spec.policy.calibration_radius_m * Eigen::Vector2d(std::cos(a), std::sin(a));
    const Wrench w = calibrationDescent(ctx, world_spec, cal_seed, common::mixSeed(cal_robot_seed, probe++), centre + offset,
                                        steps_per_tick, header);
    header.calibration.push_back({offset, w});
    samples.push_back({w, -offset});
  }
  policy->calibrate(samples);
  if (callbacks.on_header) callbacks.on_header(header);

  const RunRecording* recording = callbacks.recording;
  std::unique_ptr<TrialRecorder> recorder;
  if (recording && !recording->selection.off())
    recorder = std::make_unique<TrialRecorder>(
        recording->rate_hz, PegRingContext::recordChannels(setup_world));

  RunTotals totals{header.calibration_steps, header.calibration_sim_time_s};
  const int budget = spec.trials.max_attempts;
  const double time_limit_s = budget * spec.motion.attempt_timeout_s;
  for (int i = 0; i < spec.totalInsertions(); ++i) {
    TrialRecord rec;
    rec.insertion = i;
    const std::uint64_t world_seed = common::mixSeed(seed, kTrialWorldStream + static_cast<std::uint64_t>(i));
    const long long steps0 = ctx.steps();
    ctx.setWorld(std::make_unique<sim::World>(world_spec, world_seed));
    ctx.beginTrial(&rec, common::mixSeed(seed, kTrialRobotStream + static_cast<std::uint64_t>(i)));
    rec.grasp = sampleGrasp(spec.robot, common::mixSeed(seed, kTrialGraspStream + static_cast<std::uint64_t>(i)));
    ctx.setGrasp(rec.grasp);
    tree.haltTree();
    std::unique_ptr<bt::TickTrace> trace;  // attached only while a recorded trial runs
    if (recorder && recording->selection.captures(seed, i)) {
      recorder->reset();
      trace = std::make_unique<bt::TickTrace>(tree, 4096);
      ctx.setRecorder(recorder.get());
    }
    try {
      rec.ring_center_m = trueCentre(ctx.world().groundTruth());
      rec.start_point_m =
          rec.ring_center_m +
          sampleInitialOffset(spec.trials.initial_offset,
                              common::mixSeed(seed, kTrialOffsetStream + static_cast<std::uint64_t>(i)));
      ctx.resetAbove(rec.start_point_m);
      ctx.setTarget(rec.start_point_m);
      policy->beginInsertion(rec.start_point_m);
      bool attempt_starting = true;
      while (true) {
        if (attempt_starting) applyDisturbances(ctx, spec, world_spec, world_seed, i, ctx.attempts() + 1, rec);
        const bt::Status status = tree.tickOnce();
        if (status == bt::Status::Success) {
          rec.success = true;
          break;
        }
        attempt_starting = status == bt::Status::Failure;
        if (attempt_starting && ctx.attempts() >= budget) break;
        if (ctx.now() > time_limit_s) {
          rec.error = "trial exceeded max_attempts * attempt_timeout_s of simulated time";
          break;
        }
        for (int s = 0; s < steps_per_tick; ++s) ctx.physicsStep();
      }
      rec.inserted = ringTruth(ctx.world().groundTruth(), *world_spec.ring).inserted;
      policy->endInsertion(ctx.observations(), rec.success);
    } catch (const sim::PhysicsError& e) {
      rec.error = e.what();
      tree.haltTree();
    }
    rec.attempts = rec.success ? ctx.attempts() : budget;
    rec.model_samples = policy->modelSamples();
    rec.model_new_directions = policy->modelNewDirections();
    rec.steps = ctx.steps() - steps0;
    rec.sim_time_s = ctx.now();
    if (trace) {
      ctx.setRecorder(nullptr);
      if (recording->selection.keeps(seed, i, rec.success) && recording->on_recording)
        recording->on_recording(rec, recorder->encode(recordingHeader(spec, header, ctx.world(), tree, *trace, rec)),
                                bt::encodeBtLog(tree, trace->transitions(), 0));
      trace.reset();
    }
    ctx.endTrial();
    totals.steps += rec.steps;
    totals.sim_time_s += rec.sim_time_s;
    if (callbacks.on_trial) callbacks.on_trial(rec);
  }
  return totals;
}

}  // namespace tasks::peg_ring
