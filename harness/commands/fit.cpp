#include <cstdio>
#include <iostream>
#include <memory>

#include "common/input_error.hpp"
#include "dmp/fit.hpp"
#include "dmp/skill_file.hpp"
#include "harness/commands.hpp"
#include "harness/enum_flag.hpp"

namespace harness {
namespace {

struct FitFlags {
  std::vector<std::string> demos;
  std::string out, variant = "modified", method = "ceres";
  int basis = 30;
  double regularization = 1e-6, huber = 0, smoothing_s = 0;
};

// The flag behind a FitOptions field named in an error; fields without a flag keep their own name.
std::string flagFor(const std::string& key) {
  if (key == "basis" || key == "regularization" || key == "huber") return "--" + key;
  if (key == "smoothing_window_s") return "--smoothing";
  if (key == "demos") return "DEMO";
  return key;
}

void runFit(const FitFlags& flags) {
  dmp::FitOptions options;
  options.method = dmp::parseFitMethod(flags.method);
  options.variant = dmp::parseVariant(flags.variant);
  options.basis_count = flags.basis;
  options.regularization = flags.regularization;
  options.huber_delta = flags.huber;
  options.smoothing.window_s = flags.smoothing_s;
  std::vector<dmp::Demo> demos;
  for (const auto& path : flags.demos) demos.push_back(dmp::readDemoCsv(path));
  dmp::SkillSpec skill;
  try {
    skill = dmp::fitSkill(demos, options);
  } catch (const common::InputError& e) {
    if (!e.where().file.empty()) throw;
    throw common::InputError({"", 0, 0, flagFor(e.where().key_path)}, e.message());  // an option, not a file
  }
  if (!skill.weights.allFinite())
    throw common::InputError({flags.demos.front(), 0, 0, ""}, "the fit's weights are not finite (values too large?)");
  dmp::writeSkillFile(flags.out, skill);
  for (const auto& warning : skill.fit.warnings) std::cerr << "harness: warning: " << warning << '\n';
  for (const auto& demo : skill.fit.demos) {
    std::printf("%s: %d samples, rmse %.3f mm, max %.3f mm\n", demo.source.c_str(), demo.samples, 1e3 * demo.rmse_m,
                1e3 * demo.max_error_m);
  }
  const auto& solver = skill.fit.solver;
  std::printf("%s (%s, %d basis): %s%s%s -> %s\n", skill.fit.method.c_str(), dmp::toString(skill.variant), flags.basis,
              solver.termination.empty() ? "closed form" : solver.termination.c_str(),
              solver.termination.empty() ? "" : ", iterations ",
              solver.termination.empty() ? "" : std::to_string(solver.iterations).c_str(), flags.out.c_str());
}

}  // namespace

void addFitCommand(CLI::App& app) {
  auto opt = std::make_shared<FitFlags>();
  auto* cmd = app.add_subcommand("fit", "Fit a DMP skill to one or more demonstrations (CSV)");
  cmd->add_option("DEMO", opt->demos, "Demonstration CSV files (t,x,y,z)")->required();
  cmd->add_option("--out", opt->out, "Skill file to write (JSON)")->required()->check(nonEmptyPath());
  cmd->add_option("--variant", opt->variant, "DMP variant (default modified)")
      ->transform(enumFlag(dmp::kVariantNames));
  cmd->add_option("--basis", opt->basis, "Basis functions per dimension (default 30)");
  cmd->add_option("--method", opt->method, "Fitting method (default ceres)")
      ->transform(enumFlag(dmp::kFitMethodNames));
  cmd->add_option("--regularization", opt->regularization, "Tikhonov weight lambda (default 1e-6)");
  cmd->add_option("--huber", opt->huber, "Huber threshold on the forcing residual, m (ceres; 0 = off)");
  cmd->add_option("--smoothing", opt->smoothing_s, "Savitzky-Golay window, s (0 = 5% of the demo)");
  cmd->callback([opt] { runFit(*opt); });
}

}  // namespace harness
