#pragma once
// Test helpers of the wiping task: the three skills fitted in memory from minimum-jerk demos (so the
// tests do not depend on the committed skill files), and experiment files written to a TempDir.
#include <string>
#include <vector>

#include "dmp/fit.hpp"
#include "dmp/min_jerk.hpp"
#include "dmp/skill_file.hpp"
#include "support/temp_dir.hpp"
#include "tasks/wiping/spec.hpp"
#include "support/paths.hpp"

namespace wiping_test {

inline std::string sourcePath(const std::string& relative) { return test_support::sourceDir() + "/" + relative; }

/// A skill fitted (closed-form LWR) to one minimum-jerk demo through `knots` (3 x K) at `fractions`.
inline dmp::SkillSpec minJerkSkill(const Eigen::MatrixXd& knots, const std::vector<double>& fractions,
                                   double duration_s) {
  const int n = 400;
  Eigen::VectorXd knot_t(static_cast<Eigen::Index>(fractions.size()));
  for (std::size_t i = 0; i < fractions.size(); ++i) knot_t[static_cast<Eigen::Index>(i)] = fractions[i] * duration_s;
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(n, 0.0, duration_s);
  dmp::Demo demo;
  demo.source = "min-jerk";
  demo.columns = {"x", "y", "z"};
  demo.t_s = t;
  demo.position = dmp::minimumJerk(knot_t, knots, t);
  dmp::FitOptions options;
  options.method = dmp::FitMethod::lwr;
  options.basis_count = 20;
  return dmp::fitSkill({demo}, options);
}

/// Skill 1: a 28 cm transfer with a 4 cm arc; skill 2: a 5 cm straight lift; skill 3: a straight stroke.
struct Skills {
  std::string transfer, retreat, stroke;
};

inline Skills writeSkills(const test_support::TempDir& dir) {
  Eigen::MatrixXd arc(3, 5), lift(3, 2), line(3, 3);
  arc << 0.30, 0.31, 0.40, 0.49, 0.50, -0.20, -0.19, -0.10, -0.01, 0.00, 0.10, 0.13, 0.14, 0.13, 0.10;
  lift << 0.5, 0.5, 0.0, 0.0, 0.05, 0.10;
  line << 0.35, 0.35, 0.35, -0.15, 0.0, 0.15, 0.0, 0.0, 0.0;
  Skills s{(dir.path() / "transfer.json").string(), (dir.path() / "retreat.json").string(),
           (dir.path() / "stroke.json").string()};
  dmp::writeSkillFile(s.transfer, minJerkSkill(arc, {0.0, 0.2, 0.5, 0.8, 1.0}, 2.0));
  dmp::writeSkillFile(s.retreat, minJerkSkill(lift, {0.0, 1.0}, 1.0));
  dmp::writeSkillFile(s.stroke, minJerkSkill(line, {0.0, 0.5, 1.0}, 2.0));
  return s;
}

/// An experiment file in `dir` on worlds/tabletop.json and the shipped tree, with
/// `extra` (JSON members, without braces) appended.
inline std::string writeExperiment(const test_support::TempDir& dir, const Skills& skills, const std::string& extra = "") {
  const std::string text = R"({"kind": "experiment", "task": "wiping", "name": "test",
    "world": ")" + sourcePath("worlds/tabletop.json") +
                           R"(", "tree": ")" + sourcePath("experiments/trees/wiping.xml") + R"(",
    "skills": {"skill1_transfer": ")" + skills.transfer + R"(", "skill2_retreat": ")" + skills.retreat +
                           R"(", "skill3_stroke": ")" + skills.stroke + R"("})" + (extra.empty() ? "" : ", " + extra) +
                           "}";
  return dir.write("experiment.json", text);
}

}  // namespace wiping_test
