#include "tasks/peg_ring/spec.hpp"

#include <algorithm>
#include <cmath>

#include "common/enum_names.hpp"
#include "dmp/skill_file.hpp"
#include "tasks/node_registry.hpp"
#include "tasks/peg_ring/external_policy.hpp"
#include "tasks/peg_ring/nodes.hpp"

namespace tasks::peg_ring {
namespace {

constexpr common::EnumNames<PolicyType, 8> kPolicyTypeNames{{{PolicyType::Bls, "bls"},
                                                             {PolicyType::BlsRecursiveRidge, "bls_rr"},
                                                             {PolicyType::BlsFrozen, "bls_frozen"},
                                                             {PolicyType::Spiral, "spiral"},
                                                             {PolicyType::Random, "random"},
                                                             {PolicyType::TorqueDirection, "torque_direction"},
                                                             {PolicyType::Oracle, "oracle"},
                                                             {PolicyType::External, "external"}}};
constexpr common::EnumNames<SuccessRule, 2> kSuccessRuleNames{{{SuccessRule::Force, "force"},
                                                              {SuccessRule::Depth, "depth"}}};
constexpr common::EnumNames<DisturbanceSpec::Type, 3> kDisturbanceTypeNames{
    {{DisturbanceSpec::Type::FlangePush, "flange_push"},
     {DisturbanceSpec::Type::RingBump, "ring_bump"},
     {DisturbanceSpec::Type::SensorDrift, "sensor_drift"}}};

PolicySpec parsePolicy(const common::JsonReader& r) {
  PolicySpec p;
  p.type = common::readEnum(r, "type", kPolicyTypeNames);
  // Refused here, before a batch writes anything, where no program supplied the model (the CLI never does).
  if (p.type == PolicyType::External && !hasCorrectionModelFactory())
    throw r.error("type", "'external' is a model supplied by a program that embeds the harness "
                          "(skill_harness.run(policy=...)); none is installed here");
  if (r.has("bls")) {
    const auto b = r.object("bls");
    for (const char* derived : {"update", "seed"})
      if (b.has(derived)) throw b.error(derived, "is set by the policy type and the run's seed, not by the file");
    p.bls = bls::configFromJson(b);
  }
  p.bls.update = p.type == PolicyType::BlsRecursiveRidge ? bls::UpdateMethod::recursive_ridge
                                                         : bls::UpdateMethod::greville;
  p.calibration_directions =
      static_cast<int>(r.integerInRange("calibration_directions", 2, 360, p.calibration_directions));
  p.calibration_radius_m = r.inRange("calibration_radius_m", 1e-4, 0.02, p.calibration_radius_m);
  p.search_radius_m = r.inRange("search_radius_m", 1e-4, 0.05, p.search_radius_m);
  p.spiral_pitch_m = r.inRange("spiral_pitch_m", 1e-5, 0.01, p.spiral_pitch_m);
  p.spiral_step_m = r.inRange("spiral_step_m", 1e-5, 0.01, p.spiral_step_m);
  p.max_correction_m = r.inRange("max_correction_m", 1e-4, 0.05, p.max_correction_m);
  p.reversal_step_ratio = r.inRange("reversal_step_ratio", 0.05, 1.0, p.reversal_step_ratio);
  p.torque_step_m = r.inRange("torque_step_m", 1e-5, 0.05, p.calibration_radius_m);
  p.input_scaling = r.oneOf("input_scaling", {"per_newton", "raw"}, p.input_scaling);
  p.inputs = r.oneOf("inputs", {"raw", "tool_frame", "contact_polar"}, p.inputs);
  p.search_disk_clip = r.boolean("search_disk_clip", p.search_disk_clip);
  p.relabel = r.oneOf("relabel", {"paper", "located_centre"}, p.relabel);
  r.finish();
  return p;
}

TrialsSpec parseTrials(const common::JsonReader& r) {
  TrialsSpec t;
  t.insertions = static_cast<int>(r.integerInRange("insertions", 1, 1000000, t.insertions));
  t.max_attempts = static_cast<int>(r.integerInRange("max_attempts", 1, 10000, t.max_attempts));
  if (r.has("initial_offset")) {
    const auto o = r.object("initial_offset");
    t.initial_offset.min_radius_m = o.inRange("min_radius_m", 0.0, 0.05, t.initial_offset.min_radius_m);
    t.initial_offset.max_radius_m = o.inRange("max_radius_m", 0.0, 0.05, t.initial_offset.max_radius_m);
    t.initial_offset.density = o.oneOf("density", {"area", "radius"}, t.initial_offset.density);
    if (t.initial_offset.max_radius_m < t.initial_offset.min_radius_m)
      throw o.error("max_radius_m", "must be >= min_radius_m");
    o.finish();
  }
  r.finish();
  return t;
}

MotionSpec parseMotion(const common::JsonReader& r) {
  MotionSpec m;
  m.approach_height_m = r.inRange("approach_height_m", 1e-4, 0.5, m.approach_height_m);
  m.insert_depth_m = r.inRange("insert_depth_m", 0.0, 0.2, m.insert_depth_m);
  m.transfer_duration_s = r.inRange("transfer_duration_s", 0.01, 60.0, m.transfer_duration_s);
  m.descend_duration_s = r.inRange("descend_duration_s", 0.01, 60.0, m.descend_duration_s);
  m.retract_duration_s = r.inRange("retract_duration_s", 0.01, 60.0, m.retract_duration_s);
  m.settle_s = r.inRange("settle_s", 0.0, 10.0, m.settle_s);
  m.press_force_n = r.inRange("press_force_n", 0.0, 200.0, m.press_force_n);
  m.attempt_timeout_s = r.inRange("attempt_timeout_s", 0.05, 600.0, m.attempt_timeout_s);
  m.transfer_shape_scale = r.vector("transfer_shape_scale", 2, m.transfer_shape_scale);
  m.descend_shape_scale = r.vector("descend_shape_scale", 2, m.descend_shape_scale);
  m.retract_shape_scale = r.vector("retract_shape_scale", 2, m.retract_shape_scale);
  if (r.has("locate")) {
    const auto l = r.object("locate");
    LocateSpec& c = m.locate;
    // Bounds: a guard below the sensor's noise floor trips in free air; above 50 N a probe dents the part.
    c.guard_force_n = l.inRange("guard_force_n", 0.2, 50.0, c.guard_force_n);
    c.press_force_n = l.inRange("press_force_n", 0.0, 50.0, c.press_force_n);
    c.speed_m_per_s = l.inRange("speed_m_per_s", 1e-4, 0.5, c.speed_m_per_s);
    c.fast_speed_m_per_s = l.inRange("fast_speed_m_per_s", 1e-4, 0.5, c.fast_speed_m_per_s);
    c.max_travel_m = l.inRange("max_travel_m", 1e-4, 0.05, c.max_travel_m);
    c.approach_m = l.inRange("approach_m", 0.0, 0.05, c.approach_m);
    if (c.approach_m >= c.max_travel_m) throw l.error("approach_m", "must be shorter than max_travel_m");
    c.lift_m = l.inRange("lift_m", 0.0, 0.01, c.lift_m);
    c.settle_s = l.inRange("settle_s", 0.0, 1.0, c.settle_s);
    l.finish();
  }
  if (r.has("contact_approach")) {
    const auto a = r.object("contact_approach");
    ContactApproachSpec& c = m.contact_approach;
    // 0 = off; above 0.1 m/s the move is no slower than the descent skill it replaces.
    c.speed_m_per_s = a.inRange("speed_m_per_s", 0.0, 0.1, c.speed_m_per_s);
    c.below_top_m = a.inRange("below_top_m", 0.0, 0.02, c.below_top_m);
    c.press_ramp_s = a.inRange("press_ramp_s", 0.0, 1.0, c.press_ramp_s);
    c.above_floor_m = a.inRange("above_floor_m", 0.0, 0.02, c.above_floor_m);
    // The decision averages the second half of the settle window: the press must be reached before it.
    if (c.press_ramp_s > 0.5 * m.settle_s)
      throw a.error("press_ramp_s", "must be at most half of motion.settle_s (the decision's averaging starts there)");
    if (c.on() && m.insert_depth_m <= c.below_top_m)
      throw a.error("below_top_m", "must be less than motion.insert_depth_m");
    a.finish();
  }
  r.finish();
  return m;
}

SensingSpec parseSensing(const common::JsonReader& r) {
  SensingSpec s;
  s.contact_threshold_n = r.positive("contact_threshold_n", s.contact_threshold_n);
  s.success_threshold_n = r.positive("success_threshold_n", s.success_threshold_n);
  s.torque_length_m = r.positive("torque_length_m", s.torque_length_m);
  s.filter_window_s = r.inRange("filter_window_s", 0.0, 1.0, s.filter_window_s);
  s.debounce_s = r.inRange("debounce_s", 0.0, 1.0, s.debounce_s);
  s.success_depth_m = r.inRange("success_depth_m", 0.0, 0.02, s.success_depth_m);
  s.success_rule = common::readEnum(r, "success_rule", kSuccessRuleNames, s.success_rule);
  s.success_max_offset_m = r.inRange("success_max_offset_m", 0.0, 1.0, s.success_max_offset_m);
  s.retare_s = r.inRange("retare_s", 0.0, 1.0, s.retare_s);
  s.disturbance_tracking_m = r.inRange("disturbance_tracking_m", 0.0, 0.05, s.disturbance_tracking_m);
  if (s.success_rule == SuccessRule::Depth && !(s.success_depth_m > 0))
    throw r.error("success_rule", "'depth' needs success_depth_m > 0 (the depth is then the whole test)");
  r.finish();
  return s;
}

RobotErrorSpec parseRobot(const common::JsonReader& r) {
  RobotErrorSpec b;
  b.repeatability_m = r.inRange("repeatability_m", 0.0, 0.001, b.repeatability_m);
  b.grasp_offset_m = r.inRange("grasp_offset_m", 0.0, 0.002, b.grasp_offset_m);
  b.grasp_tilt_rad = r.inRange("grasp_tilt_rad", 0.0, 0.05, b.grasp_tilt_rad);
  r.finish();
  return b;
}

DisturbanceSpec parseDisturbance(const common::JsonReader& r) {
  DisturbanceSpec d;
  d.type = common::readEnum(r, "type", kDisturbanceTypeNames);
  d.first = static_cast<int>(r.integerInRange("first", 0, 1000000, 0));
  d.every = static_cast<int>(r.integerInRange("every", 1, 1000000, 1));
  if (d.type == DisturbanceSpec::Type::FlangePush) {
    d.attempt = static_cast<int>(r.integerInRange("attempt", 1, 10000, 1));
    d.start_s = r.nonNegative("start_s", 0.0);
    d.duration_s = r.positive("duration_s");
    d.force_n = r.vector("force_n", 3);
  } else if (d.type == DisturbanceSpec::Type::RingBump) {
    d.attempt = static_cast<int>(r.integerInRange("attempt", 1, 10000, 1));
    d.displacement_m = r.vector("displacement_m", 3);
    if (d.displacement_m.norm() > 0.02) throw r.error("displacement_m", "a bump of more than 20 mm moves the ring off the task");
  } else {
    d.rate_per_s = r.vector("rate_per_s", 6);
  }
  r.finish();
  return d;
}

TableSpec parseTable(const common::JsonReader& r) {
  TableSpec t;
  if (r.has("checkpoints")) {
    t.checkpoints.clear();
    const auto values = r.numbers("checkpoints");
    for (std::size_t i = 0; i < values.size(); ++i) {
      const double v = values[i];
      if (v < 0 || v != static_cast<double>(static_cast<int>(v)))
        throw r.error("checkpoints", "expected non-negative integers");
      if (i > 0 && v <= values[i - 1]) throw r.error("checkpoints", "expected strictly increasing values");
      t.checkpoints.push_back(static_cast<int>(v));
    }
    if (t.checkpoints.empty()) throw r.error("checkpoints", "expected at least one checkpoint");
  }
  t.window = static_cast<int>(r.integerInRange("window", 1, 100000, t.window));
  r.finish();
  return t;
}

}  // namespace

const char* policyTypeName(PolicyType type) { return common::enumName(kPolicyTypeNames, type); }

const char* successRuleName(SuccessRule rule) { return common::enumName(kSuccessRuleNames, rule); }

const char* disturbanceTypeName(DisturbanceSpec::Type type) { return common::enumName(kDisturbanceTypeNames, type); }

int PegRingSpec::totalInsertions() const {
  return std::max(trials.insertions, table.checkpoints.back() + table.window);
}

int stepsPerTick(const ExperimentHeader& header, const sim::WorldSpec& world) {
  const double ratio = 1.0 / (header.bt_rate_hz * world.dt_s);
  const long r = std::lround(ratio);
  if (r < 1 || std::abs(ratio - static_cast<double>(r)) > 1e-6 * ratio)
    throw common::InputError({header.path, 0, 0, "bt_rate_hz"},
                             "the BT period must be a whole number of physics steps (dt_s = " +
                                 std::to_string(world.dt_s) + ")");
  return static_cast<int>(r);
}

PegRingSpec parsePegRingDocument(const ExperimentSource& source) {
  const common::JsonReader r(source.experiment, source.path);
  PegRingSpec s;
  s.header = parseExperimentHeader(r, source, {"peg_ring", {"transfer", "descend", "retract"}, true, 10});
  s.policy = parsePolicy(r.object("policy"));
  s.trials = parseTrials(r.object("trials"));
  if (r.has("motion")) s.motion = parseMotion(r.object("motion"));
  if (r.has("sensing")) s.sensing = parseSensing(r.object("sensing"));
  if (r.has("robot")) s.robot = parseRobot(r.object("robot"));
  s.disturbance_profile = r.string("disturbance_profile", "nominal");
  if (r.has("disturbances"))
    for (const auto& d : r.objects("disturbances")) s.disturbances.push_back(parseDisturbance(d));
  if (r.has("table")) s.table = parseTable(r.object("table"));
  r.finish();
  if (s.policy.spiral_pitch_m > 0.001 + 1e-12 && s.policy.type == PolicyType::Spiral) {
    // The peg (38 mm) in the ring (40 mm) has 1 mm radial clearance: a wider pitch can step over the hole.
    throw common::InputError({s.header.path, 0, 0, "policy.spiral_pitch_m"}, "must be <= the 1 mm radial clearance");
  }
  return s;
}

PegRingSpec parsePegRingSpec(const ExperimentSource& source) {
  PegRingSpec s = parsePegRingDocument(source);
  const ExperimentHeader& h = s.header;
  // The world must be a ring and a peg (pointed at the tabletop, every trial would run and fail).
  s.world = sim::parseWorldSpec(h.world_document, h.world_path);
  if (!s.world.ring) throw common::InputError({h.world_path, 0, 0, "ring"}, "the peg_ring task needs a ring");
  if (s.world.tool.type != sim::ToolShape::cylinder)
    throw common::InputError({h.world_path, 0, 0, "tool.type"}, "the peg_ring task needs a cylinder (\"peg\")");
  stepsPerTick(h, s.world);
  s.skills = {dmp::readSkillFile(h.skill_paths.at("transfer")), dmp::readSkillFile(h.skill_paths.at("descend")),
              dmp::readSkillFile(h.skill_paths.at("retract"))};
  // Against this task's nodes, the very registration a run makes (with its live context).
  checkTaskTree(h.tree_path, [](bt::Factory& f) { registerPegRingNodes(f, nullptr); });
  return s;
}

PegRingSpec loadPegRingSpec(const std::string& path, const std::vector<std::string>& overrides) {
  return parsePegRingSpec(loadExperimentSource(path, overrides));
}

}  // namespace tasks::peg_ring
