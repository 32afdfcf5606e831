#pragma once
// What every experiment file has in common, whatever its task (kind "experiment"):
//
//   kind "experiment", name, description, task, world, world_overrides, tree, bt_rate_hz, skills{role: path},
//   seeds{first, count}, sweep
//
// parsed here once, with one set of limits, for every task (tasks/task.hpp); the rest of the document is the
// task's section, which only its task reads (tasks/<task>/spec.hpp). A key every experiment may have is added
// here and nowhere else. Paths are relative to the experiment file's folder. `--set key=value` overrides apply to
// the experiment document, and those under `world.` to the world file's document, before anything is validated,
// so an override is checked exactly like a value in the file.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "common/json_file.hpp"

namespace tasks {

/// The two documents of an experiment after --set overrides, before validation.
struct ExperimentSource {
  std::string path;        ///< experiment file as given
  std::string world_path;  ///< resolved path of its world file
  common::Json experiment;
  common::Json world;
};

struct SeedsSpec {
  std::uint64_t first = 1;
  int count = 10;
};
/// Limits of seeds.first and seeds.count (and of a --seeds range).
inline constexpr long long kMaxSeed = 1LL << 53;
inline constexpr int kMaxSeedCount = 100000;

/// The sweep axis whose values are objects of whole key paths, one group each (see expandSweep).
inline constexpr const char* kGroupsAxis = "groups";

/// The member of a "groups" entry that names its group (the column of tables and compare) instead of the
/// entry's key=value list: {"name": "bls_rr_polar", "policy.type": "bls_rr", ...}. Not an assignment.
inline constexpr const char* kGroupNameKey = "name";
/// A group name: 1-64 characters of a-z A-Z 0-9 . _ - + (no '=', so it never reads as an assignment).
bool isGroupName(const std::string& name);

/// One axis of a sweep: a key path (as for --set) and its values.
struct SweepAxis {
  std::string key;
  std::vector<common::Json> values;
};

/// What the header must hold for one task: its "task" value, its skill roles (exactly these keys under
/// "skills"; none: no "skills" key), whether it runs a behavior tree (then "tree" and "bt_rate_hz"), and the
/// seed count when the file gives none.
struct HeaderRules {
  std::string task;
  std::vector<std::string> skill_roles;
  bool tree = true;
  int default_seed_count = 10;
};

struct ExperimentHeader {
  std::string path;
  std::string name;  ///< non-empty, no spaces or slashes: it names result folders
  std::string description;
  std::string task;
  std::string world_path;
  std::string tree_path;                           ///< resolved; empty when the task has no tree
  double bt_rate_hz = 100.0;                       ///< the tree's tick rate (tasks with a tree)
  std::map<std::string, std::string> skill_paths;  ///< role -> resolved path (each file exists)
  SeedsSpec seeds;
  std::vector<SweepAxis> sweep;  ///< sorted by key (common::Json keeps keys sorted; see expandSweep)
  common::Json experiment_document;  ///< after overrides: the config echo of summary.json
  common::Json world_document;       ///< after overrides; parsed by lib/sim (sim::parseWorldSpec)
};

/// Reads the header's keys through `r` (a reader of source.experiment, so r.finish() counts them as known)
/// and checks that the files exist. Throws common::InputError naming the key.
ExperimentHeader parseExperimentHeader(const common::JsonReader& r, const ExperimentSource& source,
                                       const HeaderRules& rules);

/// The experiment's "task" (InputError naming the file if it is missing or not a string).
std::string experimentTask(const ExperimentSource& source);

/// Reads the experiment file and its world file and applies `overrides` ("key.path=value"; "world.…" goes
/// to the world document). Throws common::InputError naming the file (or --set) and the key.
ExperimentSource loadExperimentSource(const std::string& path, const std::vector<std::string>& overrides = {});

/// One point of the sweep's product: a group of runs.
struct SweepPoint {
  std::string name;                      ///< "policy.type=spiral,world.contact.model=linear"; "" without sweep
  std::vector<std::string> assignments;  ///< as --set strings
};

/// The product of the axes in their order in the vector (the last axis varies fastest); one empty point
/// without axes. A value that is a non-empty object sets each of its members under the axis's key (one
/// point per object, named "key.a=x,key.b=y" in the object's key order): groups that differ in several keys.
/// Under the axis "groups" (kGroupsAxis) an object's members are whole key paths: {"policy.type": "oracle",
/// "trials.insertions": 20} is the group "policy.type=oracle,trials.insertions=20", and with a member
/// "name": "floor" the group "floor" (kGroupNameKey; parseExperimentHeader checks names and their uniqueness). The batch planner (harness/src/batch/run_plan.cpp) first arranges the axes in the order the
/// experiment file writes them, which common::Json does not keep.
std::vector<SweepPoint> expandSweep(const std::vector<SweepAxis>& axes);

/// `source` with the point's assignments applied (errors name the sweep); not yet validated.
ExperimentSource sourceForPoint(const ExperimentSource& source, const SweepPoint& point);

/// Parses "A..B" (inclusive) or a single seed "A". Throws common::InputError naming --seeds.
std::vector<std::uint64_t> parseSeedRange(const std::string& text);

}  // namespace tasks
