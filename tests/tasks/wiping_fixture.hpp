#pragma once
// Test helpers of the wiping task: the three skills fitted in memory from minimum-jerk demos (so the
// tests do not depend on the committed skill files), and experiment files written to a TempDir.
#include <string>
#include <vector>

#include "dmp/fit.hpp"
#include "dmp/min_jerk.hpp"
#include "dmp/skill_file.hpp"
#include "support/temp_dir.hpp"
#include "sim/world.hpp"
#include "tasks/wiping/spec.hpp"
#include "tasks/wiping/wiping_controller.hpp"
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

/// One stroke of skill 3 from `from` to `to` at `force_n` (guard `threshold_n`): the skills written and read
/// back, the setup pointing at them (so the rig stays where it was made), and the pad put 2 cm above `from`
/// at the run's yaw for `world`.
class StrokeRig {
 public:
  StrokeRig(sim::World& world, const Eigen::Vector2d& from, const Eigen::Vector2d& to, double force_n,
            double threshold_n) {
    const Skills files = writeSkills(dir_);
    transfer_ = dmp::readSkillFile(files.transfer);
    retreat_ = dmp::readSkillFile(files.retreat);
    stroke_ = dmp::readSkillFile(files.stroke);
    setup.force.contact_force_n = force_n;
    setup.force.contact_threshold_n = threshold_n;
    tasks::wiping::CleaningSpec cleaning;
    cleaning.start_m = from;
    cleaning.end_m = to;
    setup.frame = tasks::wiping::SweepFrame::fromCleaning(cleaning);
    setup.skill1 = &transfer_;
    setup.skill2 = &retreat_;
    setup.skill3 = &stroke_;
    setup.pad_yaw_rad = tasks::wiping::padYawFor(setup.frame, world);
    Eigen::Isometry3d pad = Eigen::Isometry3d::Identity();
    pad.linear() = Eigen::AngleAxisd(setup.pad_yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    pad.translation() = Eigen::Vector3d(from.x(), from.y(), 0.02);
    world.resetFlange(pad * world.flangeToToolTip().inverse());
  }
  StrokeRig(const StrokeRig&) = delete;
  StrokeRig& operator=(const StrokeRig&) = delete;

  tasks::wiping::WipingSetup setup;

 private:
  test_support::TempDir dir_;
  dmp::SkillSpec transfer_, retreat_, stroke_;
};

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
