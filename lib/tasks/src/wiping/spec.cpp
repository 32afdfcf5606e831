#include "tasks/wiping/spec.hpp"

#include "common/enum_names.hpp"
#include "dmp/skill_file.hpp"
#include "tasks/node_registry.hpp"
#include "tasks/wiping/nodes.hpp"

namespace tasks::wiping {
namespace {

constexpr common::EnumNames<PerceptionSource, 2> kPerceptionSourceNames{
    {{PerceptionSource::camera, "camera"}, {PerceptionSource::oracle, "oracle"}}};

Eigen::Vector2d vector2(const common::JsonReader& r, const std::string& key, const Eigen::Vector2d& fallback) {
  return r.vector(key, 2, fallback);
}

CleaningSpec parseCleaning(const common::JsonReader& r) {
  CleaningSpec c;
  c.start_m = vector2(r, "start_m", c.start_m);
  c.end_m = vector2(r, "end_m", c.end_m);
  if ((c.end_m - c.start_m).norm() < 0.05) throw r.error("end_m", "must be at least 5 cm from start_m");
  c.overshoot_m = r.inRange("overshoot_m", 0.0, 0.2, c.overshoot_m);
  c.start_clearance_m = r.inRange("start_clearance_m", 0.0, 0.2, c.start_clearance_m);
  r.finish();
  return c;
}

MotionSpec parseMotion(const common::JsonReader& r) {
  MotionSpec m;
  m.hover_height_m = r.inRange("hover_height_m", 0.005, 0.5, m.hover_height_m);
  m.transfer_height_scale = r.inRange("transfer_height_scale", 0.0, 20.0, m.transfer_height_scale);
  m.upright_transfer = r.boolean("upright_transfer", m.upright_transfer);
  m.transfer_speed_m_per_s = r.inRange("transfer_speed_m_per_s", 0.01, 2.0, m.transfer_speed_m_per_s);
  m.retreat_speed_m_per_s = r.inRange("retreat_speed_m_per_s", 0.01, 2.0, m.retreat_speed_m_per_s);
  m.min_duration_s = r.inRange("min_duration_s", 0.05, 10.0, m.min_duration_s);
  m.stroke_speed_m_per_s = r.inRange("stroke_speed_m_per_s", 0.01, 1.0, m.stroke_speed_m_per_s);
  m.approach_speed_m_per_s = r.inRange("approach_speed_m_per_s", 0.005, 0.5, m.approach_speed_m_per_s);
  m.contact_speed_m_per_s = r.inRange("contact_speed_m_per_s", 0.001, 0.5, m.contact_speed_m_per_s);
  m.slow_zone_m = r.inRange("slow_zone_m", 0.0, 0.2, m.slow_zone_m);
  m.arrive_tolerance_m = r.inRange("arrive_tolerance_m", 1e-4, 0.1, m.arrive_tolerance_m);
  m.settle_timeout_s = r.inRange("settle_timeout_s", 0.0, 10.0, m.settle_timeout_s);
  m.arrive_speed_m_per_s = r.inRange("arrive_speed_m_per_s", 0.0, 2.0, m.arrive_speed_m_per_s);
  m.transfer_max_speed_m_per_s = r.inRange("transfer_max_speed_m_per_s", 0.0, 5.0, m.transfer_max_speed_m_per_s);
  m.stroke_phase_stop_gain_per_m2 = r.inRange("stroke_phase_stop_gain_per_m2", 0.0, 1e8, m.stroke_phase_stop_gain_per_m2);
  r.finish();
  return m;
}

ForceSpec parseForce(const common::JsonReader& r) {
  ForceSpec f;
  f.contact_force_n = r.inRange("contact_force_n", 0.1, 200.0, f.contact_force_n);
  f.contact_threshold_n = r.inRange("contact_threshold_n", 0.01, 200.0, f.contact_threshold_n);
  if (f.contact_threshold_n >= f.contact_force_n)
    throw r.error("contact_threshold_n", "must be below contact_force_n");
  f.admittance_gain_m_per_n_s = r.inRange("admittance_gain_m_per_n_s", 0.0, 1.0, f.admittance_gain_m_per_n_s);
  f.proportional_gain = r.inRange("proportional_gain", 0.0, 10.0, f.proportional_gain);
  f.feedforward = r.boolean("feedforward", f.feedforward);
  f.max_press_depth_m = r.inRange("max_press_depth_m", 0.0, 0.1, f.max_press_depth_m);
  f.settle_s = r.inRange("settle_s", 0.0, 5.0, f.settle_s);
  f.max_landing_height_m = r.inRange("max_landing_height_m", 0.0, 0.1, f.max_landing_height_m);
  r.finish();
  return f;
}

DragSpec parseDrag(const common::JsonReader& r) {
  DragSpec d;
  if (r.string("type") != "drag") throw r.error("type", "expected \"drag\" (a hand pulling the flange)");
  d.stroke = static_cast<int>(r.integerInRange("stroke", 1, 1000, d.stroke));
  d.progress = r.inRange("progress", 0.0, 0.99, d.progress);
  d.duration_s = r.inRange("duration_s", 0.01, 10.0, d.duration_s);
  d.displacement_m = r.vector("displacement_m", 3);
  if (d.displacement_m.norm() > 1.0) throw r.error("displacement_m", "longer than 1 m");
  d.stiffness_n_per_m = r.inRange("stiffness_n_per_m", 100.0, 1e6, d.stiffness_n_per_m);
  r.finish();
  return d;
}

PerceptionSpec parsePerception(const common::JsonReader& r) {
  PerceptionSpec p;
  p.source = common::readEnum(r, "source", kPerceptionSourceNames, PerceptionSource::camera);
  DetectionSpec& d = p.detection;
  d.plane_inlier_m = r.inRange("plane_inlier_m", 1e-4, 0.1, d.plane_inlier_m);
  d.plane_iterations = static_cast<int>(r.integerInRange("plane_iterations", 1, 20, d.plane_iterations));
  d.min_height_m = r.inRange("min_height_m", 1e-4, 0.5, d.min_height_m);
  d.max_height_m = r.inRange("max_height_m", 1e-4, 1.0, d.max_height_m);
  if (d.max_height_m <= d.min_height_m) throw r.error("max_height_m", "must exceed min_height_m");
  d.min_pixels = static_cast<int>(r.integerInRange("min_pixels", 1, 100000, d.min_pixels));
  d.self_filter_margin_m = r.inRange("self_filter_margin_m", 0.0, 0.2, d.self_filter_margin_m);
  p.match_gate_m = r.inRange("match_gate_m", 1e-4, 0.5, p.match_gate_m);
  p.remember_hidden_parts = r.boolean("remember_hidden_parts", p.remember_hidden_parts);
  r.finish();
  return p;
}

}  // namespace

WipingSpec parseWipingDocument(const ExperimentSource& source) {
  const common::JsonReader r(source.experiment, source.path);
  WipingSpec s;
  s.header = parseExperimentHeader(r, source, {"wiping", {"skill1_transfer", "skill2_retreat", "skill3_stroke"}, true, 1});
  s.max_sim_time_s = r.inRange("max_sim_time_s", 0.1, 3600.0, s.max_sim_time_s);
  s.path_sample_period_s = r.inRange("path_sample_period_s", 1e-3, 1.0, s.path_sample_period_s);
  if (r.has("cleaning")) s.cleaning = parseCleaning(r.object("cleaning"));
  if (r.has("motion")) s.motion = parseMotion(r.object("motion"));
  if (r.has("force")) s.force = parseForce(r.object("force"));
  if (r.has("recovery")) {
    const auto rec = r.object("recovery");
    s.recovery.deviation_threshold_m = rec.inRange("deviation_threshold_m", 1e-3, 0.5, s.recovery.deviation_threshold_m);
    rec.finish();
  }
  if (r.has("disturbances"))
    for (const auto& d : r.objects("disturbances")) s.disturbances.push_back(parseDrag(d));
  if (r.has("perception")) s.perception = parsePerception(r.object("perception"));
  if (r.has("log")) {
    const auto log = r.object("log");
    s.log_tick_trace = log.boolean("tick_trace", s.log_tick_trace);
    s.log_detections = log.boolean("detections", s.log_detections);
    log.finish();
  }
  r.finish();
  return s;
}

WipingSpec parseWipingSpec(const ExperimentSource& source) {
  WipingSpec s = parseWipingDocument(source);
  const ExperimentHeader& h = s.header;
  // The world must be a tabletop with a wiper; lib/sim validates the rest of it.
  s.world = sim::parseWorldSpec(h.world_document, h.world_path);
  if (s.world.tool.type != sim::ToolShape::box)
    throw common::InputError({h.world_path, 0, 0, "tool.type"}, "the wiping task needs a box pad (\"wiper\")");
  if (!s.world.parts) throw common::InputError({h.world_path, 0, 0, "parts"}, "the wiping task needs parts");
  if (s.perception.source == PerceptionSource::camera && !s.world.camera)
    throw common::InputError({h.world_path, 0, 0, "camera"},
                             "perception.source is \"camera\" (the default) but the world has no camera");
  s.perception.detection.part_size_m = s.world.parts->size_m.head<2>().maxCoeff();
  // Skills 1 and 2 move in 3-D; the stroke may be planar.
  const auto skill = [&](const char* role, int min_dimension) {
    const std::string& path = h.skill_paths.at(role);
    dmp::SkillSpec k = dmp::readSkillFile(path);
    if (k.dimension() < min_dimension || k.dimension() > 3)
      throw common::InputError({path, 0, 0, "dimension"}, "the wiping task needs a " +
                                                              std::string(min_dimension == 3 ? "3-D" : "2-D or 3-D") +
                                                              " skill here");
    return k;
  };
  s.skills = {skill("skill1_transfer", 3), skill("skill2_retreat", 3), skill("skill3_stroke", 2)};
  // Against this task's nodes, the very registration a run makes (with its live context).
  checkTaskTree(h.tree_path, [](bt::Factory& f) { registerWipingNodes(f, nullptr); });
  return s;
}

WipingSpec loadWipingSpec(const std::string& path, const std::vector<std::string>& overrides) {
  return parseWipingSpec(loadExperimentSource(path, overrides));
}

}  // namespace tasks::wiping
