#include "tasks/experiment_header.hpp"

#include <filesystem>
#include <map>

#include "common/path_probe.hpp"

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

// The experiment's own "world_overrides" (["robot=robots/cobot6.json", ...]): one world file serves the
// flange and the arm variants of an experiment, as `--set world.…` would, but recorded in the file.
void applyWorldOverrides(ExperimentSource& source) {
  const auto it = source.experiment.find("world_overrides");
  if (it == source.experiment.end()) return;
  const common::JsonReader r(source.experiment, source.path);
  for (const auto& a : r.strings("world_overrides"))
    common::applyOverride(source.world, a, source.path + " (world_overrides)");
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
  if (!world_loaded || world_changed) {
    loadWorld(source);
    applyWorldOverrides(source);
  }
  for (const auto& a : assignments)
    if (isWorldAssignment(a)) common::applyOverride(source.world, a.substr(6), origin + " (world)");
}

std::string existingFile(const common::JsonReader& r, const std::string& base, const std::string& key) {
  const std::string p = common::resolveRelativeTo(base, r.string(key));
  const common::PathProbe probe = common::probePath(p);
  if (probe.kind != common::PathKind::regular_file) throw r.error(key, common::whyNotAFile(probe, p));
  return p;
}

// A "groups" entry may carry a short "name" for its column (instead of its key=value list): a run-file-safe
// word, unique within the axis.
void checkGroupNames(const common::JsonReader& parent, const common::Json& groups) {
  std::map<std::string, std::size_t> seen;
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const common::Json& g = groups[i];
    if (!g.is_object() || !g.contains(kGroupNameKey)) continue;
    const std::string key = std::string("sweep.") + kGroupsAxis + "[" + std::to_string(i) + "]." + kGroupNameKey;
    const common::Json& name = g.at(kGroupNameKey);
    if (!name.is_string()) throw parent.error(key, "expected a string: the group's column name");
    const std::string text = name.get<std::string>();
    if (!isGroupName(text))
      throw parent.error(key, "'" + text + "' is not a group name: 1-64 characters of a-z A-Z 0-9 . _ - +, "
                              "and no '=' (it names the group's run files)");
    if (g.size() < 2) throw parent.error(key, "a group of a name alone sets nothing");
    const auto [it, fresh] = seen.emplace(text, i);
    if (!fresh)
      throw parent.error(key, "'" + text + "' names groups " + std::to_string(it->second) + " and " +
                                  std::to_string(i) + " of the sweep");
  }
}

std::vector<SweepAxis> parseSweep(const common::JsonReader& parent) {
  std::vector<SweepAxis> axes;
  const common::Json& raw = parent.raw("sweep");
  if (!raw.is_object()) throw parent.error("sweep", "expected an object of key paths to lists of values");
  for (auto it = raw.begin(); it != raw.end(); ++it) {
    if (!it->is_array() || it->empty())
      throw parent.error("sweep." + it.key(), "expected a non-empty list of values");
    if (it.key() == kGroupsAxis) checkGroupNames(parent, *it);
    axes.push_back({it.key(), std::vector<common::Json>(it->begin(), it->end())});
  }
  return axes;
}

}  // namespace

ExperimentHeader parseExperimentHeader(const common::JsonReader& r, const ExperimentSource& source,
                                       const HeaderRules& rules) {
  ExperimentHeader h;
  h.path = source.path;
  if (r.string("kind") != "experiment") throw r.error("kind", "expected \"experiment\"");
  h.name = r.string("name");
  if (h.name.empty() || h.name.find_first_of("/\\ \t\n") != std::string::npos)
    throw r.error("name", "expected a non-empty name without spaces or slashes (it names result files)");
  h.description = r.string("description", "");
  h.task = r.string("task");
  if (h.task != rules.task) throw r.error("task", "expected \"" + rules.task + "\"");
  r.string("world");  // resolved by loadExperimentSource
  if (r.has("world_overrides")) r.strings("world_overrides");  // applied by loadExperimentSource
  h.world_path = source.world_path;
  if (rules.tree) {
    h.tree_path = existingFile(r, source.path, "tree");
    h.bt_rate_hz = r.inRange("bt_rate_hz", 1.0, 10000.0, h.bt_rate_hz);
  }
  if (!rules.skill_roles.empty()) {
    const auto skills = r.object("skills");
    for (const auto& role : rules.skill_roles) h.skill_paths[role] = existingFile(skills, source.path, role);
    skills.finish();
  }
  h.seeds.count = rules.default_seed_count;
  if (r.has("seeds")) {
    const auto seeds = r.object("seeds");
    h.seeds.first = static_cast<std::uint64_t>(seeds.integerInRange("first", 0, kMaxSeed, 1));
    h.seeds.count = static_cast<int>(seeds.integerInRange("count", 1, kMaxSeedCount, h.seeds.count));
    seeds.finish();
  }
  if (r.has("sweep")) h.sweep = parseSweep(r);
  h.experiment_document = source.experiment;
  h.world_document = source.world;
  return h;
}

std::string experimentTask(const ExperimentSource& source) {
  const auto it = source.experiment.find("task");
  if (it == source.experiment.end() || !it->is_string())
    throw common::InputError({source.path, 0, 0, "task"}, "missing string: the experiment's task");
  return it->get<std::string>();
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

bool isGroupName(const std::string& name) {
  if (name.empty() || name.size() > 64) return false;
  for (const char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
                    c == '_' || c == '-' || c == '+';
    if (!ok) return false;
  }
  return true;
}

std::vector<SweepPoint> expandSweep(const std::vector<SweepAxis>& axes) {
  std::vector<SweepPoint> points{SweepPoint{}};
  for (const auto& axis : axes) {
    std::vector<SweepPoint> next;
    for (const auto& p : points)
      for (const auto& value : axis.values) {
        SweepPoint q = p;
        const auto assign = [&q](const std::string& key, const common::Json& v) {
          const std::string text = v.is_string() ? v.get<std::string>() : v.dump();
          q.name += (q.name.empty() ? "" : ",") + key + "=" + text;
          q.assignments.push_back(key + "=" + v.dump());
        };
        // An object value is several assignments at once (one group per object, not their product):
        // {"type": "bls", "inputs": "raw"} under "policy" sets policy.inputs and policy.type; under the axis
        // "groups" the members are whole key paths ({"policy.type": "bls", "trials.insertions": 20}).
        if (value.is_object() && !value.empty()) {
          const bool named = axis.key == kGroupsAxis && value.contains(kGroupNameKey);
          const std::string before = q.name;
          for (auto member = value.begin(); member != value.end(); ++member) {
            if (named && member.key() == kGroupNameKey) continue;
            assign(axis.key == kGroupsAxis ? member.key() : axis.key + "." + member.key(), *member);
          }
          // A named group's column is its name; the assignments are the same either way.
          if (named)
            q.name = before + (before.empty() ? "" : ",") + value.at(kGroupNameKey).get<std::string>();
        } else {
          assign(axis.key, value);
        }
        next.push_back(std::move(q));
      }
    points = std::move(next);
  }
  return points;
}

ExperimentSource sourceForPoint(const ExperimentSource& source, const SweepPoint& point) {
  ExperimentSource copy = source;
  applyAssignments(copy, point.assignments, source.path + " (sweep)", true);
  return copy;
}

std::vector<std::uint64_t> parseSeedRange(const std::string& text) {
  const auto bad = [&] {
    return common::InputError({"--seeds", 0, 0, ""}, "expected A..B or A with integers A <= B, found '" + text + "'");
  };
  const auto dots = text.find("..");
  const std::string a = dots == std::string::npos ? text : text.substr(0, dots);
  const std::string b = dots == std::string::npos ? text : text.substr(dots + 2);
  const auto parse = [&](const std::string& s) {
    if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos || s.size() > 16) throw bad();
    const std::uint64_t v = std::stoull(s);
    if (v > static_cast<std::uint64_t>(kMaxSeed)) throw bad();
    return v;
  };
  const std::uint64_t lo = parse(a), hi = parse(b);
  if (hi < lo || hi - lo >= static_cast<std::uint64_t>(kMaxSeedCount)) throw bad();
  std::vector<std::uint64_t> seeds;
  for (std::uint64_t s = lo; s <= hi; ++s) seeds.push_back(s);
  return seeds;
}

}  // namespace tasks
