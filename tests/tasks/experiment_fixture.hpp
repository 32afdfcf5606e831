#pragma once
// A minimal, valid experiment in a temp dir (world, tree and skill files exist), for parser tests.
#include <string>
#include <vector>

#include "support/temp_dir.hpp"
#include "tasks/peg_ring/spec.hpp"

namespace tasks_test {

inline std::string minimalExperimentJson(const std::string& extra = "") {
  return R"({
  "kind": "experiment", "name": "t", "task": "peg_ring",
  "world": "world.json", "tree": "tree.xml",
  "skills": {"transfer": "s1.json", "descend": "s2.json", "retract": "s3.json"},
  "seeds": {"first": 3, "count": 2},
  "policy": {"type": "spiral"},
  "trials": {"insertions": 4, "max_attempts": 7})" +
         extra + "\n}";
}

/// Writes the experiment (with `extra` members appended) and its companions; returns the experiment path.
inline std::string writeExperiment(const test_support::TempDir& dir, const std::string& extra = "") {
  dir.write("world.json", R"({"kind": "world", "contact": {"model": "linear"}, "dt_s": 0.001})");
  dir.write("tree.xml", "<root BTCPP_format=\"4\"/>");
  for (const char* s : {"s1.json", "s2.json", "s3.json"}) dir.write(s, "{}");
  return dir.write("exp.json", minimalExperimentJson(extra));
}

/// The experiment document alone (header and peg-ring section): the companions above are placeholders.
inline tasks::peg_ring::PegRingSpec loadDocument(const std::string& path, const std::vector<std::string>& sets = {}) {
  return tasks::peg_ring::parsePegRingDocument(tasks::loadExperimentSource(path, sets));
}

}  // namespace tasks_test
