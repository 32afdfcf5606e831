#include "tasks/peg_ring/validate.hpp"

#include "bt/factory.hpp"
#include "dmp/skill_file.hpp"
#include "sim/world_spec.hpp"
#include "tasks/experiment_spec.hpp"
#include "tasks/node_registry.hpp"

namespace tasks::peg_ring {

void validateExperiment(const std::string& path) {
  const ExperimentSource source = loadExperimentSource(path);
  const ExperimentSpec base = parseExperimentSpec(source);
  bt::Factory factory;
  registerTaskNodes(factory);
  for (const auto& point : expandSweep(base)) {
    const ExperimentSpec spec = point.assignments.empty() ? base : specForPoint(source, point);
    sim::parseWorldSpec(spec.world_document, spec.world_path);
    for (const auto& [role, skill] : spec.skill_paths) dmp::readSkillFile(skill);
    factory.createTreeFromFile(spec.tree_path);
  }
}

}  // namespace tasks::peg_ring
