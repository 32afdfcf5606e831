#include <memory>

#include "harness/commands.hpp"

namespace harness {

void addRolloutCommand(CLI::App& app) {
  struct Options {
    std::string skill, out, start, goal, scale, variant;
    double tau_s = 0, dt_s = 0;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("rollout", "Integrate a skill to a trajectory CSV (t,x,y,z,vx,vy,vz)");
  cmd->add_option("SKILL", opt->skill, "Skill file (JSON)")->required();
  cmd->add_option("--out", opt->out, "Trajectory CSV to write")->required();
  cmd->add_option("--start", opt->start, "New start x,y,z (default: the demo's)");
  cmd->add_option("--goal", opt->goal, "New goal x,y,z (default: the demo's)");
  cmd->add_option("--scale", opt->scale, "Shape scale b,c (width, height)");
  cmd->add_option("--tau", opt->tau_s, "Duration in seconds (default: the demo's)");
  cmd->add_option("--dt", opt->dt_s, "Integration step in seconds");
  cmd->add_option("--variant", opt->variant, "Override the skill's variant")
      ->check(CLI::IsMember({"classic", "rotation", "modified"}));
  cmd->callback([] { throw NotImplemented("rollout"); });
}

}  // namespace harness
