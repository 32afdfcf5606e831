#include "tasks/wiping/wiping_cli.hpp"

#include <algorithm>
#include <cstdio>
#include <iostream>

#include "bt/factory.hpp"
#include "dmp/skill_file.hpp"
#include "tasks/experiment_spec.hpp"
#include "tasks/wiping/wiping_nodes.hpp"
#include "tasks/wiping/wiping_runner.hpp"

namespace tasks::wiping {

bool isWipingExperimentFile(const std::string& path) { return isWipingExperiment(common::readJsonFile(path)); }

void runWipingCommand(const WipingCommandOptions& options) {
  const WipingExperimentSpec spec = loadWipingExperiment(options.experiment, options.sets);
  WipingRunOptions run;
  run.out_dir = options.out_dir.empty() ? "out/" + spec.name : options.out_dir;
  if (!options.seeds.empty()) run.seeds = parseSeedRange(options.seeds);
  run.quiet = options.quiet;
  const auto runs = runWipingExperiment(spec, run);
  const common::Json summary = summaryToJson(spec, runs);
  double wall = 0, sim = 0;
  long long steps = 0;
  for (const auto& r : runs) {
    wall += r.wall_s;
    sim += r.sim_time_s;
    steps += r.steps;
  }
  std::printf("%s: %s, %.0f %% of the parts in the end zone, %.1f strokes, skill executions 1/2/3 = %s/%s/%s,\n"
              "force RMS error %.2f N (set %.1f N, max %.1f N), max deviation %.3f m, %d recoveries\n",
              spec.name.c_str(), summary["success"].get<bool>() ? "table clean" : "NOT clean",
              100.0 * summary["parts_in_zone_fraction"].get<double>(), summary["strokes"].get<double>(),
              summary["skill_executions"]["skill1_transfer"].dump().c_str(),
              summary["skill_executions"]["skill2_retreat"].dump().c_str(),
              summary["skill_executions"]["skill3_stroke"].dump().c_str(), summary["force_rms_error_n"].get<double>(),
              spec.force.contact_force_n, summary["force_max_n"].get<double>(), summary["max_deviation_m"].get<double>(),
              summary["recoveries"].get<int>());
  std::printf("%zu runs -> %s\nwall time %.1f s, simulated time %.1f s (real-time factor %.1f), %lld steps, %.0f steps/s\n",
              runs.size(), run.out_dir.c_str(), wall, sim, sim / std::max(1e-9, wall), steps,
              static_cast<double>(steps) / std::max(1e-9, wall));
}

void validateWipingExperiment(const std::string& path) {
  const WipingExperimentSpec spec = loadWipingExperiment(path);
  // Skills 1 and 2 move in 3-D; the stroke may be planar.
  for (const auto& [p, min_dimension] : {std::pair{spec.skill1_path, 3}, std::pair{spec.skill2_path, 3},
                                         std::pair{spec.skill3_path, 2}}) {
    const dmp::SkillSpec s = dmp::readSkillFile(p);
    if (s.dimension() < min_dimension || s.dimension() > 3)
      throw common::InputError({p, 0, 0, "dimension"}, "the wiping task needs a " +
                                                            std::string(min_dimension == 3 ? "3-D" : "2-D or 3-D") +
                                                            " skill here");
  }
  bt::Factory factory;
  registerWipingNodes(factory);
  factory.createTreeFromFile(spec.tree_path);
}

}  // namespace tasks::wiping
