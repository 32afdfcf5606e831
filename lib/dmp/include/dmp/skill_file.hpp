#pragma once
// Skill files (JSON, kind "skill"): a SkillSpec, written with shortest round-trip number formatting so
// that read(write(spec)) == spec bit for bit. Layout:
//   { "kind": "skill", "format_version": 1, "variant": "modified", "dimension": 3, "columns": ["x","y","z"],
//     "alpha": 4, "k": 156.25, "d": 25, "tau_s": 1.2,
//     "basis": {"centers": [...N], "widths": [...N]},
//     "weights": [[...N], ...D],                      // row r = dimension r, metres
//     "demo": {"start": [...D], "goal": [...D]},
//     "fit": {"method": "ceres", "regularization": 1e-6, "huber_delta": 0, "smoothing_window_s": 0.05,
//             "demos": [{"source", "samples", "duration_s", "rmse_m", "max_error_m"}],
//             "solver": {"termination", "iterations", "initial_cost", "final_cost", "time_s",
//                        "parameters", "residuals", "linear_solver"},
//             "warnings": [...]} }
// Unknown keys are errors; every problem names the file and key path.
#include <string>

#include "common/json_file.hpp"
#include "dmp/skill_spec.hpp"

namespace dmp {

common::Json skillToJson(const SkillSpec& spec);
/// Throws common::InputError (file = `source`) naming the key of the first problem.
SkillSpec skillFromJson(const common::Json& document, const std::string& source);

SkillSpec readSkillFile(const std::string& path);
/// Atomic write (temp file + rename).
void writeSkillFile(const std::string& path, const SkillSpec& spec);

}  // namespace dmp
