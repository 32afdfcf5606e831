#include "tasks/experiment_spec.hpp"

#include <filesystem>
#include <sstream>

namespace tasks {
namespace {

namespace fs = std::filesystem;

bool isWorldAssignment(const std::string& assignment) { return assignment.rfind("world.", 0) == 0; }

void loadWorld(ExperimentSource& source) {
  const auto it = source.experiment.find("world");
  if (it == source.experiment.end() || !it->is_string())
    throw common::InputError({source.path, 0, 0, "world"}, "missing string: the world file's path");
  source.world_path = common::resolveRelativeTo(source.path, it->get<std::string>());
  source.world = common::readJsonFile(source.world_path);
}

// Experiment-level assignments first (one of them may change the world file), then the world's own.
void applyAssignments(ExperimentSource& source, const std::vector<std::string>& assignments,
                      const std::string& origin, bool world_loaded) {
  bool world_changed = false;
  for (const auto& a : assignments) {
    if (isWorldAssignment(a)) continue;
    common::applyOverride(source.experiment, a, origin);
    world_changed = world_changed || a.rfind("world=", 0) == 0;
  }
  if (!world_loaded || world_changed) loadWorld(source);
  for (const auto& a : assignments)
    if (isWorldAssignment(a)) common::applyOverride(source.world, a.substr(6), origin + " (world)");
}

PolicyType parsePolicyType(const common::JsonReader& r) {
  const std::string t = r.oneOf("type", {"bls", "bls_rr", "bls_frozen", "spiral", "random"});
  if (t == "bls") return PolicyType::Bls;
  if (t == "bls_rr") return PolicyType::BlsRecursiveRidge;
  if (t == "bls_frozen") return PolicyType::BlsFrozen;
  if (t == "spiral") return PolicyType::Spiral;
  return PolicyType::Random;
}

PolicySpec parsePolicy(const common::JsonReader& r) {
  PolicySpec p;
  p.type = parsePolicyType(r);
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
  p.input_scaling = r.oneOf("input_scaling", {"per_newton", "raw"}, p.input_scaling);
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
  r.finish();
  return m;
}

SensingSpec parseSensing(const common::JsonReader& r) {
  SensingSpec s;
  s.contact_threshold_n = r.positive("contact_threshold_n", s.contact_threshold_n);
  s.success_threshold_n = r.positive("success_threshold_n", s.success_threshold_n);
  s.torque_length_m = r.positive("torque_length_m", s.torque_length_m);
  r.finish();
  return s;
}

DisturbanceSpec parseDisturbance(const common::JsonReader& r) {
  DisturbanceSpec d;
  const std::string type = r.oneOf("type", {"flange_push", "ring_bump", "sensor_drift"});
  d.first = static_cast<int>(r.integerInRange("first", 0, 1000000, 0));
  d.every = static_cast<int>(r.integerInRange("every", 1, 1000000, 1));
  if (type == "flange_push") {
    d.type = DisturbanceSpec::Type::FlangePush;
    d.attempt = static_cast<int>(r.integerInRange("attempt", 1, 10000, 1));
    d.start_s = r.nonNegative("start_s", 0.0);
    d.duration_s = r.positive("duration_s");
    d.force_n = r.vector("force_n", 3);
  } else if (type == "ring_bump") {
    d.type = DisturbanceSpec::Type::RingBump;
    d.attempt = static_cast<int>(r.integerInRange("attempt", 1, 10000, 1));
    d.displacement_m = r.vector("displacement_m", 3);
    if (d.displacement_m.norm() > 0.02) throw r.error("displacement_m", "a bump of more than 20 mm moves the ring off the task");
  } else {
    d.type = DisturbanceSpec::Type::SensorDrift;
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

std::vector<SweepAxis> parseSweep(const common::JsonReader& parent) {
  std::vector<SweepAxis> axes;
  const common::Json& raw = parent.raw("sweep");
  if (!raw.is_object()) throw parent.error("sweep", "expected an object of key paths to lists of values");
  for (auto it = raw.begin(); it != raw.end(); ++it) {
    if (!it->is_array() || it->empty())
      throw parent.error("sweep." + it.key(), "expected a non-empty list of values");
    axes.push_back({it.key(), std::vector<common::Json>(it->begin(), it->end())});
  }
  return axes;
}

}  // namespace

const char* policyTypeName(PolicyType type) {
  switch (type) {
    case PolicyType::Bls: return "bls";
    case PolicyType::BlsRecursiveRidge: return "bls_rr";
    case PolicyType::BlsFrozen: return "bls_frozen";
    case PolicyType::Spiral: return "spiral";
    case PolicyType::Random: return "random";
  }
  return "?";
}

const char* disturbanceTypeName(DisturbanceSpec::Type type) {
  switch (type) {
    case DisturbanceSpec::Type::FlangePush: return "flange_push";
    case DisturbanceSpec::Type::RingBump: return "ring_bump";
    case DisturbanceSpec::Type::SensorDrift: return "sensor_drift";
  }
  return "?";
}

int ExperimentSpec::totalInsertions() const {
  return std::max(trials.insertions, table.checkpoints.back() + table.window);
}

ExperimentSource loadExperimentSource(const std::string& path, const std::vector<std::string>& overrides) {
  ExperimentSource source;
  source.path = path;
  source.experiment = common::readJsonFile(path);
  if (!source.experiment.is_object())
    throw common::InputError({path, 0, 0, ""}, "expected a JSON object at the top level");
  applyAssignments(source, overrides, "--set", false);
  return source;
}

ExperimentSpec parseExperimentSpec(const ExperimentSource& source) {
  const common::JsonReader r(source.experiment, source.path);
  ExperimentSpec s;
  s.path = source.path;
  if (r.string("kind") != "experiment") throw r.error("kind", "expected \"experiment\"");
  s.name = r.string("name");
  if (s.name.empty() || s.name.find_first_of("/\\ \t\n") != std::string::npos)
    throw r.error("name", "expected a non-empty name without spaces or slashes (it names result files)");
  s.description = r.string("description", "");
  s.task = r.oneOf("task", {"peg_ring"});
  r.string("world");  // resolved by loadExperimentSource
  s.world_path = source.world_path;
  s.tree_path = common::resolveRelativeTo(source.path, r.string("tree"));
  if (!fs::is_regular_file(s.tree_path)) throw r.error("tree", "file not found: " + s.tree_path);
  {
    const auto skills = r.object("skills");
    for (const char* role : {"transfer", "descend", "retract"}) {
      const std::string p = common::resolveRelativeTo(source.path, skills.string(role));
      if (!fs::is_regular_file(p)) throw skills.error(role, "file not found: " + p);
      s.skill_paths[role] = p;
    }
    skills.finish();
  }
  s.bt_rate_hz = r.inRange("bt_rate_hz", 1.0, 10000.0, s.bt_rate_hz);
  if (r.has("seeds")) {
    const auto seeds = r.object("seeds");
    s.seeds.first = static_cast<std::uint64_t>(seeds.integerInRange("first", 0, (1LL << 53), 1));
    s.seeds.count = static_cast<int>(seeds.integerInRange("count", 1, 100000, s.seeds.count));
    seeds.finish();
  }
  s.policy = parsePolicy(r.object("policy"));
  s.trials = parseTrials(r.object("trials"));
  if (r.has("motion")) s.motion = parseMotion(r.object("motion"));
  if (r.has("sensing")) s.sensing = parseSensing(r.object("sensing"));
  s.disturbance_profile = r.string("disturbance_profile", "nominal");
  if (r.has("disturbances"))
    for (const auto& d : r.objects("disturbances")) s.disturbances.push_back(parseDisturbance(d));
  if (r.has("table")) s.table = parseTable(r.object("table"));
  if (r.has("sweep")) s.sweep = parseSweep(r);
  r.finish();
  if (s.policy.spiral_pitch_m > 0.001 + 1e-12 && s.policy.type == PolicyType::Spiral) {
    // The peg (38 mm) in the ring (40 mm) has 1 mm radial clearance: a wider pitch can step over the hole.
    throw common::InputError({s.path, 0, 0, "policy.spiral_pitch_m"}, "must be <= the 1 mm radial clearance");
  }
  s.experiment_document = source.experiment;
  s.world_document = source.world;
  return s;
}

ExperimentSpec loadExperimentSpec(const std::string& path, const std::vector<std::string>& overrides) {
  return parseExperimentSpec(loadExperimentSource(path, overrides));
}

std::vector<SweepPoint> expandSweep(const ExperimentSpec& spec) {
  std::vector<SweepPoint> points{SweepPoint{}};
  for (const auto& axis : spec.sweep) {
    std::vector<SweepPoint> next;
    for (const auto& p : points)
      for (const auto& value : axis.values) {
        SweepPoint q = p;
        const std::string text = value.is_string() ? value.get<std::string>() : value.dump();
        q.name += (q.name.empty() ? "" : ",") + axis.key + "=" + text;
        q.assignments.push_back(axis.key + "=" + value.dump());
        next.push_back(std::move(q));
      }
    points = std::move(next);
  }
  return points;
}

ExperimentSpec specForPoint(const ExperimentSource& source, const SweepPoint& point) {
  ExperimentSource copy = source;
  applyAssignments(copy, point.assignments, source.path + " (sweep)", true);
  return parseExperimentSpec(copy);
}

std::vector<std::uint64_t> parseSeedRange(const std::string& text) {
  const auto bad = [&] {
    return common::InputError({"--seeds", 0, 0, ""}, "expected A..B or A with integers A <= B, found '" + text + "'");
  };
  const auto dots = text.find("..");
  const std::string a = dots == std::string::npos ? text : text.substr(0, dots);
  const std::string b = dots == std::string::npos ? text : text.substr(dots + 2);
  const auto parse = [&](const std::string& s) {
    if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos || s.size() > 15) throw bad();
    return static_cast<std::uint64_t>(std::stoull(s));
  };
  const std::uint64_t lo = parse(a), hi = parse(b);
  if (hi < lo || hi - lo > 100000) throw bad();
  std::vector<std::uint64_t> seeds;
  for (std::uint64_t s = lo; s <= hi; ++s) seeds.push_back(s);
  return seeds;
}

}  // namespace tasks
