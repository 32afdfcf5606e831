#include "sim/world_spec.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "camera_parse.hpp"
#include "common/enum_names.hpp"
#include "robot/robot_spec.hpp"

namespace sim {
namespace {

using common::JsonReader;

// "peg" and "wiper", the names of the shapes' first uses, are what the committed worlds say.
constexpr common::EnumNames<ToolShape, 5> kToolShapeNames{{{ToolShape::cylinder, "cylinder"},
                                                          {ToolShape::box, "box"},
                                                          {ToolShape::sphere, "sphere"},
                                                          {ToolShape::cylinder, "peg"},
                                                          {ToolShape::box, "wiper"}}};
constexpr common::EnumNames<ContactModel, 3> kContactModelNames{{{ContactModel::rigid, "rigid"},
                                                                 {ContactModel::linear, "linear"},
                                                                 {ContactModel::hunt_crossley, "hunt_crossley"}}};

Eigen::Vector3d vec3(const JsonReader& r, const std::string& key, const Eigen::Vector3d& fallback) {
  return r.vector(key, 3, fallback);
}
Eigen::Vector2d vec2(const JsonReader& r, const std::string& key, const Eigen::Vector2d& fallback) {
  return r.vector(key, 2, fallback);
}
// Body sizes. Below 0.1 mm a body is thinner than what the collision detection resolves (contacts are
// found within contact.margin_m, up to 0.2 mm, of a surface); above 100 m it is no part of a work cell.
constexpr double kMinSizeM = 1e-4, kMaxSizeM = 100.0;

std::string sizeRangeError(double v) {
  std::ostringstream msg;
  msg << "a size of " << v << " m is outside [" << kMinSizeM << ", " << kMaxSizeM
      << "] m: below 0.1 mm the collision detection cannot resolve it, above 100 m it is no work cell";
  return msg.str();
}

double lengthM(const JsonReader& r, const std::string& key) {
  const double v = r.number(key);
  if (!(v >= kMinSizeM && v <= kMaxSizeM)) throw r.error(key, sizeRangeError(v));
  return v;
}
double lengthM(const JsonReader& r, const std::string& key, double fallback) {
  return r.has(key) ? lengthM(r, key) : fallback;
}

Eigen::Vector3d size3(const JsonReader& r, const std::string& key, const Eigen::Vector3d& fallback) {
  const Eigen::Vector3d v = vec3(r, key, fallback);
  for (int i = 0; i < 3; ++i)
    if (!(v[i] >= kMinSizeM && v[i] <= kMaxSizeM)) throw r.error(key, sizeRangeError(v[i]));
  return v;
}
Eigen::Vector3d nonNegative3(const JsonReader& r, const std::string& key, const Eigen::Vector3d& fallback) {
  const Eigen::Vector3d v = vec3(r, key, fallback);
  if ((v.array() < 0).any()) throw r.error(key, "every component must be >= 0");
  return v;
}

// A body's mass: Bullet takes 0 as "static", and masses far outside this range make its solver's
// effective-mass ratios meaningless.
double massKg(const JsonReader& r, const std::string& key, double fallback) {
  const double v = r.number(key, fallback);
  if (!(v > 1e-9 && v < 1e6)) throw r.error(key, "expected a mass in (1e-09, 1e+06) kg, found " + std::to_string(v));
  return v;
}

// What parses but cannot be simulated: the flange must start above the table, and the impedance law's
// spring (an explicit impulse, integrated semi-implicitly by Bullet; its damping is exact) is stable only
// for K dt^2 / m < 4, m the flange and tool.
void checkPlausible(const JsonReader& root, const WorldSpec& w) {
  if (!(w.flange.start_position_m.z() > w.table.top_z_m))
    throw root.error("flange.start_position_m", "the flange starts at z = " + std::to_string(w.flange.start_position_m.z()) +
                                                    " m, not above the table top (table.top_z_m = " +
                                                    std::to_string(w.table.top_z_m) + " m)");
  const double m = w.flange.mass_kg + w.tool.mass_kg;
  const double k_max = 4.0 * m / (w.dt_s * w.dt_s);
  for (int i = 0; i < 3; ++i)
    if (!(w.impedance.stiffness_n_per_m[i] < k_max)) {
      std::ostringstream msg;
      msg << "stiffness " << w.impedance.stiffness_n_per_m[i] << " N/m is beyond what dt_s = " << w.dt_s
          << " s can integrate: the impedance step is stable for K < 4 m / dt^2 = " << k_max << " N/m (m = flange + tool = "
          << m << " kg)";
      throw root.error("impedance.stiffness_n_per_m", msg.str());
    }
}

// Contact laws within what materials can be. The stiffness is bounded through the force it gives at 1 mm
// of penetration, k (1 mm)^n <= 1e9 N: for the linear law 1e12 N/m, about a diamond anvil's stiffness at a
// millimetre contact (E* ~ 1e12 Pa), far above steel on steel. Beyond that Bullet's implicit spring is a
// rigid contact by another name, and a typo (1e300) reaches the solver as a number without meaning.
// Damping: 1e9 N s/m is critical damping of that stiffness on a 250 t body; a Hunt-Crossley alpha
// 3 (1 - e) / (2 v) above 1e4 s/m would mean an impact slower than 0.15 mm/s.
constexpr double kMaxContactForceAt1mmN = 1e9, kMaxLinearDampingNsPerM = 1e9, kMaxHcAlphaSPerM = 1e4;

MaterialSpec parseMaterial(const JsonReader& r, double hc_exponent) {
  MaterialSpec m;
  m.friction = r.inRange("friction", 0.0, 10.0, m.friction);
  m.restitution = r.inRange("restitution", 0.0, 1.0, m.restitution);
  const auto stiffness = [&](const char* key, double fallback, double n, const char* unit) {
    const double k = r.positive(key, fallback);
    const double k_max = kMaxContactForceAt1mmN / std::pow(1e-3, n);
    if (!(k <= k_max)) {
      std::ostringstream msg;
      msg << "stiffness " << k << " " << unit << " gives " << k * std::pow(1e-3, n)
          << " N at 1 mm of penetration, beyond any material (at most " << k_max << " " << unit << ")";
      throw r.error(key, msg.str());
    }
    return k;
  };
  m.linear_stiffness_n_per_m = stiffness("linear_stiffness_n_per_m", m.linear_stiffness_n_per_m, 1.0, "N/m");
  m.linear_damping_n_s_per_m =
      r.inRange("linear_damping_n_s_per_m", 0.0, kMaxLinearDampingNsPerM, m.linear_damping_n_s_per_m);
  m.hc_stiffness_n_per_m_pow_n =
      stiffness("hc_stiffness_n_per_m_pow_n", m.hc_stiffness_n_per_m_pow_n, hc_exponent, "N/m^n");
  m.hc_damping_s_per_m = r.inRange("hc_damping_s_per_m", 0.0, kMaxHcAlphaSPerM, m.hc_damping_s_per_m);
  r.finish();
  return m;
}

RingSpec parseRing(const JsonReader& r) {
  RingSpec s;
  s.inner_diameter_m = lengthM(r, "inner_diameter_m");
  s.outer_diameter_m = lengthM(r, "outer_diameter_m", s.outer_diameter_m);
  if (s.outer_diameter_m <= s.inner_diameter_m)
    throw r.error("outer_diameter_m", "must be larger than inner_diameter_m");
  s.height_m = lengthM(r, "height_m", s.height_m);
  const double wall_m = 0.5 * (s.outer_diameter_m - s.inner_diameter_m);
  s.chamfer_m = r.inRange("chamfer_m", 0.0, std::min(wall_m, s.height_m) * 0.9, s.chamfer_m);
  s.pieces = static_cast<int>(r.integerInRange("pieces", 32, 512, s.pieces));
  s.feet = static_cast<int>(r.integerInRange("feet", 3, 64, s.feet));
  s.foot_height_m = r.inRange("foot_height_m", 1e-4, 0.01, s.foot_height_m);
  s.mass_kg = massKg(r, "mass_kg", s.mass_kg);
  s.clamped = r.boolean("clamped", s.clamped);
  s.material = r.string("material", s.material);
  s.position_m = vec2(r, "position_m", s.position_m);
  s.yaw_rad = r.number("yaw_rad", s.yaw_rad);
  s.position_jitter_m = r.inRange("position_jitter_m", 0.0, 0.1, s.position_jitter_m);
  s.insertion_depth_m = r.inRange("insertion_depth_m", 0.0, s.height_m, s.insertion_depth_m);
  r.finish();
  return s;
}

ToolSpec parseTool(const JsonReader& r) {
  ToolSpec t;
  t.type = common::readEnum(r, "type", kToolShapeNames);
  if (t.type == ToolShape::cylinder) {
    t.diameter_m = lengthM(r, "diameter_m", t.diameter_m);
    t.length_m = lengthM(r, "length_m", t.length_m);
    t.end_crown_radius_m = r.nonNegative("end_crown_radius_m", t.end_crown_radius_m);
    const double crown = t.end_crown_radius_m;  // ≥ the diameter: a shallow cap, not a dome
    if (crown > 0 && crown < t.diameter_m)
      throw r.error("end_crown_radius_m", "expected 0 (flat) or at least the diameter (" +
                                              std::to_string(t.diameter_m) + " m), found " + std::to_string(crown));
  } else if (t.type == ToolShape::sphere) {
    t.diameter_m = lengthM(r, "diameter_m", t.diameter_m);
  } else {
    t.size_m = size3(r, "size_m", t.size_m);
  }
  t.mass_kg = massKg(r, "mass_kg", t.mass_kg);
  t.material = r.string("material", t.material);
  r.finish();
  return t;
}

PartsSpec parseParts(const JsonReader& r) {
  PartsSpec p;
  p.count = static_cast<int>(r.integerInRange("count", 0, 1000, p.count));
  p.size_m = size3(r, "size_m", p.size_m);
  p.mass_kg = massKg(r, "mass_kg", p.mass_kg);
  p.material = r.string("material", p.material);
  p.region_min_m = vec2(r, "region_min_m", p.region_min_m);
  p.region_max_m = vec2(r, "region_max_m", p.region_max_m);
  if ((p.region_max_m.array() <= p.region_min_m.array()).any())
    throw r.error("region_max_m", "must exceed region_min_m in x and y");
  r.finish();
  return p;
}

void parseSections(const JsonReader& root, WorldSpec& w) {
  if (root.has("solver")) {
    const auto r = root.object("solver");
    w.solver.iterations = static_cast<int>(r.integerInRange("iterations", 1, 1000, w.solver.iterations));
    w.solver.erp = r.inRange("erp", 0.0, 1.0, w.solver.erp);
    w.solver.cfm = r.nonNegative("cfm", w.solver.cfm);
    w.solver.split_impulse = r.boolean("split_impulse", w.solver.split_impulse);
    r.finish();
  }
  if (root.has("contact")) {
    const auto r = root.object("contact");
    w.contact.model = common::readEnum(r, "model", kContactModelNames, ContactModel::linear);
    w.contact.margin_m = r.inRange("margin_m", 1e-6, 2e-4, w.contact.margin_m);
    w.contact.hc_exponent = r.inRange("hc_exponent", 1.0, 3.0, w.contact.hc_exponent);
    w.contact.hc_min_penetration_m = r.inRange("hc_min_penetration_m", 1e-9, 1e-3, w.contact.hc_min_penetration_m);
    w.contact.prune_ring_pieces = r.boolean("prune_ring_pieces", w.contact.prune_ring_pieces);
    // Hunt-Crossley's depth^n per point is not affine in the gap, so the moments no longer fix its wrench: its
    // worlds keep the full crescent, and one that asks for the reduction is refused.
    const bool hunt_crossley = w.contact.model == ContactModel::hunt_crossley;
    w.contact.reduce_crescent = r.boolean("reduce_crescent", !hunt_crossley);
    if (w.contact.reduce_crescent && hunt_crossley)
      throw r.error("reduce_crescent", "is exact only for the linear and rigid models, not hunt_crossley");
    r.finish();
  }
  if (root.has("sensor")) {
    const auto r = root.object("sensor");
    w.sensor.rate_hz = r.positive("rate_hz", w.sensor.rate_hz);
    w.sensor.force_noise_std_n = r.nonNegative("force_noise_std_n", w.sensor.force_noise_std_n);
    w.sensor.torque_noise_std_nm = r.nonNegative("torque_noise_std_nm", w.sensor.torque_noise_std_nm);
    w.sensor.bias = r.vector("bias", 6, w.sensor.bias);
    w.sensor.bias_walk_force_n_per_sqrt_s =
        r.inRange("bias_walk_force_n_per_sqrt_s", 0.0, 100.0, w.sensor.bias_walk_force_n_per_sqrt_s);
    w.sensor.bias_walk_torque_nm_per_sqrt_s =
        r.inRange("bias_walk_torque_nm_per_sqrt_s", 0.0, 10.0, w.sensor.bias_walk_torque_nm_per_sqrt_s);
    w.sensor.lowpass_cutoff_hz = r.nonNegative("lowpass_cutoff_hz", w.sensor.lowpass_cutoff_hz);
    w.sensor.tare = r.boolean("tare", w.sensor.tare);
    r.finish();
  }
  if (root.has("impedance")) {
    const auto r = root.object("impedance");
    auto& i = w.impedance;
    i.stiffness_n_per_m = nonNegative3(r, "stiffness_n_per_m", i.stiffness_n_per_m);
    i.damping_n_s_per_m = nonNegative3(r, "damping_n_s_per_m", i.damping_n_s_per_m);
    i.stiffness_nm_per_rad = nonNegative3(r, "stiffness_nm_per_rad", i.stiffness_nm_per_rad);
    i.damping_nm_s_per_rad = nonNegative3(r, "damping_nm_s_per_rad", i.damping_nm_s_per_rad);
    i.gravity_compensation = r.boolean("gravity_compensation", i.gravity_compensation);
    r.finish();
  }
  if (root.has("safety")) {
    const auto r = root.object("safety");
    w.safety.max_speed_m_per_s = r.positive("max_speed_m_per_s", w.safety.max_speed_m_per_s);
    w.safety.max_penetration_m = r.positive("max_penetration_m", w.safety.max_penetration_m);
    w.safety.max_distance_m = r.positive("max_distance_m", w.safety.max_distance_m);
    r.finish();
  }
  if (root.has("probe")) {
    const auto r = root.object("probe");
    auto& p = w.probe;
    p.approach_height_m = r.inRange("approach_height_m", 0.0, 0.5, p.approach_height_m);
    p.descent_speed_m_per_s = r.positive("descent_speed_m_per_s", p.descent_speed_m_per_s);
    p.press_depth_m = r.inRange("press_depth_m", 0.0, 0.1, p.press_depth_m);
    p.settle_s = r.inRange("settle_s", 0.0, 60.0, p.settle_s);
    r.finish();
  }
}

void checkMaterial(const JsonReader& root, const WorldSpec& w, const std::string& section,
                   const std::string& name) {
  if (!w.materials.count(name))
    throw common::InputError({root.file(), 0, 0, section + ".material"},
                             "unknown material '" + name + "' (not in 'materials')");
}

}  // namespace

const char* toString(ContactModel model) { return common::enumName(kContactModelNames, model); }

RobotSpec readRobotFile(const std::string& path) {
  const std::string absolute = std::filesystem::absolute(path).lexically_normal().string();
  return detail::parseRobotSpec(common::Json(absolute), absolute);
}

WorldSpec parseWorldSpec(const common::Json& document, const std::string& source) {
  if (!document.is_object()) throw common::InputError({source, 0, 0, ""}, "expected a JSON object");
  const JsonReader root(document, source);
  if (root.string("kind") != "world")
    throw root.error("kind", "expected 'world', found '" + root.string("kind") + "'");
  WorldSpec w;
  w.source = source;
  w.name = root.string("name", "world");
  w.dt_s = root.inRange("dt_s", 1e-5, 0.01, w.dt_s);
  w.gravity_m_per_s2 = vec3(root, "gravity_m_per_s2", w.gravity_m_per_s2);
  // 100 m/s^2 (about 10 g) is beyond any cell on a planet's surface; a larger number is a typo that the
  // solver would integrate into a blow-up.
  if (!(w.gravity_m_per_s2.norm() <= 100.0))
  {
    std::ostringstream msg;
    msg << "|g| = " << w.gravity_m_per_s2.norm() << " m/s^2 is beyond 100 m/s^2 (about 10 g)";
    throw root.error("gravity_m_per_s2", msg.str());
  }
  parseSections(root, w);

  const auto materials = root.object("materials");
  for (const auto& item : root.raw("materials").items()) {
    w.materials[item.key()] = parseMaterial(materials.object(item.key()), w.contact.hc_exponent);
  }
  materials.finish();

  if (root.has("table")) {
    const auto r = root.object("table");
    w.table.size_m = size3(r, "size_m", w.table.size_m);
    w.table.center_m = vec2(r, "center_m", w.table.center_m);
    w.table.top_z_m = r.number("top_z_m", w.table.top_z_m);
    w.table.material = r.string("material", w.table.material);
    r.finish();
  }
  checkMaterial(root, w, "table", w.table.material);
  if (root.has("ring")) {
    w.ring = parseRing(root.object("ring"));
    checkMaterial(root, w, "ring", w.ring->material);
  }
  if (root.has("parts")) {
    w.parts = parseParts(root.object("parts"));
    checkMaterial(root, w, "parts", w.parts->material);
  }
  if (root.has("camera")) w.camera = detail::parseCameraSpec(root.object("camera"));
  w.tool = parseTool(root.object("tool"));
  checkMaterial(root, w, "tool", w.tool.material);
  if (w.ring && w.tool.type == ToolShape::cylinder && w.tool.diameter_m >= w.ring->inner_diameter_m)
    throw common::InputError({source, 0, 0, "tool.diameter_m"}, "the peg must be thinner than the ring's hole");
  if (root.has("flange")) {
    const auto r = root.object("flange");
    w.flange.mass_kg = massKg(r, "mass_kg", w.flange.mass_kg);
    w.flange.size_m = size3(r, "size_m", w.flange.size_m);
    w.flange.start_position_m = vec3(r, "start_position_m", w.flange.start_position_m);
    r.finish();
  }
  if (root.has("robot")) {
    w.robot = detail::parseRobotSpec(root.raw("robot"), source);
    if (!w.robot->material.empty()) checkMaterial(root, w, "robot", w.robot->material);
  }
  root.finish();
  checkPlausible(root, w);
  return w;
}

WorldSpec loadWorldSpec(const std::string& path, const std::vector<std::string>& overrides) {
  common::Json document = common::readJsonFile(path);
  for (const auto& assignment : overrides) common::applyOverride(document, assignment);
  return parseWorldSpec(document, path);
}

Eigen::Isometry3d nominalRingPose(const WorldSpec& spec) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  if (!spec.ring) return pose;
  pose.translation() << spec.ring->position_m.x(), spec.ring->position_m.y(),
      spec.table.top_z_m + spec.ring->foot_height_m + spec.ring->height_m;
  pose.linear() = Eigen::AngleAxisd(spec.ring->yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return pose;
}

}  // namespace sim
