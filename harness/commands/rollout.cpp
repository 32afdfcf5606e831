#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "common/atomic_file.hpp"
#include "common/input_error.hpp"
#include "dmp/rollout.hpp"
#include "dmp/skill_file.hpp"
#include "harness/commands.hpp"
#include "harness/enum_flag.hpp"

namespace harness {
namespace {

struct RolloutFlags {
  std::string skill, out, start, goal, scale, variant, integrator = "rk4";
  double tau_s = 0, dt_s = 1e-3;
  bool run_on = false;
};

common::InputError flagError(const std::string& flag, const std::string& message) {
  return common::InputError({"", 0, 0, flag}, message);
}

// "a,b,c" -> numbers; the flag names itself in errors.
Eigen::VectorXd parseNumbers(const std::string& text, const std::string& flag) {
  std::vector<double> values;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    char* end = nullptr;
    const double value = std::strtod(item.c_str(), &end);
    if (item.empty() || end != item.c_str() + item.size()) throw flagError(flag, "expected numbers separated by commas, found '" + text + "'");
    if (!std::isfinite(value)) throw flagError(flag, "values must be finite, found '" + item + "'");
    values.push_back(value);
  }
  if (values.empty() || text.back() == ',') throw flagError(flag, "expected numbers separated by commas, found '" + text + "'");
  return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

// The flag behind a RolloutOptions field named in an error; fields without a flag keep their own name.
std::string flagFor(const std::string& key) {
  if (key == "tau_s") return "--tau";
  if (key == "dt_s") return "--dt";
  if (key == "start" || key == "goal" || key == "scale" || key == "variant") return "--" + key;
  return key;
}

std::string formatCsv(const dmp::Trajectory& trajectory) {
  std::ostringstream out;
  out << std::setprecision(17) << "t";
  for (const auto& name : trajectory.columns) out << ',' << name;
  for (const auto& name : trajectory.columns) out << ",v" << name;
  out << '\n';
  for (Eigen::Index i = 0; i < trajectory.t_s.size(); ++i) {
    out << trajectory.t_s(i);
    for (Eigen::Index r = 0; r < trajectory.position.rows(); ++r) out << ',' << trajectory.position(r, i);
    for (Eigen::Index r = 0; r < trajectory.velocity.rows(); ++r) out << ',' << trajectory.velocity(r, i);
    out << '\n';
  }
  return out.str();
}

void runRollout(const RolloutFlags& flags) {
  const dmp::SkillSpec skill = dmp::readSkillFile(flags.skill);
  dmp::RolloutOptions options;
  if (!flags.start.empty()) options.start = parseNumbers(flags.start, "--start");
  if (!flags.goal.empty()) options.goal = parseNumbers(flags.goal, "--goal");
  if (!flags.scale.empty()) {
    const Eigen::VectorXd scale = parseNumbers(flags.scale, "--scale");
    if (scale.size() != 2) throw flagError("--scale", "expected two numbers b,c (width, height)");
    options.scale_b = scale(0);
    options.scale_c = scale(1);
  }
  if (!flags.variant.empty()) options.variant = dmp::parseVariant(flags.variant);
  options.integrator = dmp::parseIntegrator(flags.integrator);
  options.tau_s = flags.tau_s;
  options.dt_s = flags.dt_s;
  options.run_on = flags.run_on;
  dmp::Trajectory trajectory;
  try {
    trajectory = dmp::rolloutTrajectory(skill, options);
  } catch (const common::InputError& e) {
    if (!e.where().file.empty()) throw;
    if (e.where().key_path == "skill") throw common::InputError({flags.skill, 0, 0, ""}, e.message());
    if (e.where().key_path.rfind("skill.", 0) == 0)
      throw common::InputError({flags.skill, 0, 0, e.where().key_path.substr(6)}, e.message());
    throw flagError(flagFor(e.where().key_path), e.message());
  }
  for (const auto& warning : trajectory.warnings) std::cerr << "harness: warning: " << warning << '\n';
  common::writeFileAtomic(flags.out, formatCsv(trajectory));
  std::cout << flags.out << ": " << trajectory.t_s.size() << " samples over " << trajectory.t_s(trajectory.t_s.size() - 1)
            << " s\n";
}

}  // namespace

void addRolloutCommand(CLI::App& app) {
  auto opt = std::make_shared<RolloutFlags>();
  auto* cmd = app.add_subcommand("rollout", "Integrate a skill to a trajectory CSV (t,x,y,z,vx,vy,vz)");
  cmd->add_option("SKILL", opt->skill, "Skill file (JSON)")->required();
  cmd->add_option("--out", opt->out, "Trajectory CSV to write")->required()->check(nonEmptyPath());
  cmd->add_option("--start", opt->start, "New start x,y,z (default: the demo's)");
  cmd->add_option("--goal", opt->goal, "New goal x,y,z (default: the demo's)");
  cmd->add_option("--scale", opt->scale, "Shape scale b,c (width, height; modified variant)");
  cmd->add_option("--tau", opt->tau_s, "Duration in seconds (default: the demo's)");
  cmd->add_option("--dt", opt->dt_s, "Integration step in seconds (default 0.001)");
  cmd->add_option("--variant", opt->variant, "Override the skill's variant")
      ->transform(enumFlag(dmp::kVariantNames));
  cmd->add_option("--integrator", opt->integrator, "Integrator (default rk4)")->transform(enumFlag(dmp::kIntegratorNames));
  cmd->add_flag("--run-on", opt->run_on, "Continue past tau until the goal is reached (1e-4 m)");
  cmd->callback([opt] { runRollout(*opt); });
}

}  // namespace harness
