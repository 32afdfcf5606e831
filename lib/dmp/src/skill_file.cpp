#include "dmp/skill_file.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "common/atomic_file.hpp"
#include "dmp/fit.hpp"
#include "dmp/rollout.hpp"

namespace dmp {
namespace {

using common::Json;
using common::JsonReader;

constexpr double kMaxAlpha = 700.0, kMinStableStepS = 1e-6;

// The names head the columns of every CSV a rollout writes (t,x,y,z,vx,...): they must stay one field each
// and tell the columns apart, as the demo CSV's header must.
void checkColumnNames(const JsonReader& root, const std::vector<std::string>& names) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string key = "columns[" + std::to_string(i) + "]";
    const std::string& name = names[i];
    if (name.empty() || name == "t") throw root.error(key, "a column needs a name other than '' and 't'");
    for (const char c : name)
      if (static_cast<unsigned char>(c) < 0x20 || c == ',' || c == '"' || c == 0x7f)
        throw root.error(key, "a column name may not hold a comma, a quote or a control character (a line break)");
    if (name.front() == ' ' || name.back() == ' ') throw root.error(key, "a column name may not start or end with a space");
    for (std::size_t j = 0; j < i; ++j)
      if (names[j] == name) throw root.error(key, "column name '" + name + "' given twice");
  }
}

std::string shortNumber(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}


Json toArray(const Eigen::VectorXd& v) { return Json(std::vector<double>(v.data(), v.data() + v.size())); }

Eigen::MatrixXd readMatrix(const JsonReader& reader, const std::string& key, Eigen::Index rows, Eigen::Index cols) {
  const Json& rows_json = reader.raw(key);
  if (!rows_json.is_array() || static_cast<Eigen::Index>(rows_json.size()) != rows)
    throw reader.error(key, "expected an array of " + std::to_string(rows) + " rows (one per dimension)");
  Eigen::MatrixXd out(rows, cols);
  for (Eigen::Index r = 0; r < rows; ++r) {
    const Json& row = rows_json[static_cast<std::size_t>(r)];
    const std::string where = key + "[" + std::to_string(r) + "]";
    if (!row.is_array() || static_cast<Eigen::Index>(row.size()) != cols)
      throw reader.error(where, "expected an array of " + std::to_string(cols) + " numbers (one per basis)");
    for (Eigen::Index c = 0; c < cols; ++c) {
      const Json& value = row[static_cast<std::size_t>(c)];
      if (!value.is_number()) throw reader.error(where + "[" + std::to_string(c) + "]", "expected a number");
      out(r, c) = value.get<double>();
      if (!std::isfinite(out(r, c))) throw reader.error(where + "[" + std::to_string(c) + "]", "must be finite");
    }
  }
  return out;
}

}  // namespace

Json skillToJson(const SkillSpec& spec) {
  Json weights = Json::array();
  for (Eigen::Index r = 0; r < spec.weights.rows(); ++r) weights.push_back(toArray(spec.weights.row(r).transpose()));
  Json demos = Json::array();
  for (const DemoFitReport& d : spec.fit.demos)
    demos.push_back({{"source", d.source}, {"samples", d.samples}, {"duration_s", d.duration_s},
                     {"rmse_m", d.rmse_m}, {"max_error_m", d.max_error_m}});
  const SolverReport& s = spec.fit.solver;
  return Json{{"kind", "skill"},
              {"format_version", 1},
              {"variant", toString(spec.variant)},
              {"dimension", spec.dimension()},
              {"columns", spec.columns},
              {"alpha", spec.alpha},
              {"k", spec.k},
              {"d", spec.d},
              {"tau_s", spec.tau_s},
              {"basis", {{"centers", toArray(spec.basis.centers)}, {"widths", toArray(spec.basis.widths)}}},
              {"weights", weights},
              {"demo", {{"start", toArray(spec.demo_start)}, {"goal", toArray(spec.demo_goal)}}},
              {"fit",
               {{"method", spec.fit.method},
                {"regularization", spec.fit.regularization},
                {"huber_delta", spec.fit.huber_delta},
                {"smoothing_window_s", spec.fit.smoothing_window_s},
                {"demos", demos},
                {"solver",
                 {{"termination", s.termination}, {"iterations", s.iterations}, {"initial_cost", s.initial_cost},
                  {"final_cost", s.final_cost}, {"time_s", s.time_s}, {"parameters", s.parameters},
                  {"residuals", s.residuals}, {"linear_solver", s.linear_solver}}},
                {"warnings", spec.fit.warnings}}}};
}

SkillSpec skillFromJson(const Json& document, const std::string& source) {
  if (!document.is_object()) throw common::InputError({source, 0, 0, ""}, "expected a JSON object");
  const JsonReader root(document, source);
  SkillSpec spec;
  if (root.oneOf("kind", {"skill"}) != "skill") throw root.error("kind", "expected 'skill'");
  root.integerInRange("format_version", 1, 1);
  spec.variant = common::readEnum(root, "variant", kVariantNames);
  spec.columns = root.strings("columns");
  const auto D = static_cast<Eigen::Index>(spec.columns.size());
  if (D < 1) throw root.error("columns", "need at least one dimension name");
  checkColumnNames(root, spec.columns);
  if (root.integer("dimension") != D)
    throw root.error("dimension", "does not match the " + std::to_string(D) + " names in 'columns'");
  spec.alpha = root.positive("alpha");
  // The phase is exp(-alpha t / tau): beyond 700 it is below the smallest normal double before t = tau,
  // and every basis function past the first sample is unreachable.
  if (spec.alpha > kMaxAlpha) throw root.error("alpha", "alpha = " + shortNumber(spec.alpha) + " is above " +
                                                             shortNumber(kMaxAlpha) + ": the phase exp(-alpha t/tau) "
                                                             "underflows to 0 before t = tau");
  spec.k = root.positive("k");
  spec.d = root.positive("d");
  spec.tau_s = root.positive("tau_s");
  // A spring and damper that no controller could integrate at the skill's own duration.
  const double stable_step_s = maxStableStep_s(spec.k, spec.d, spec.tau_s, Integrator::rk4);
  if (!(stable_step_s >= kMinStableStepS))
    throw root.error(spec.k >= spec.d * spec.d / 4 ? "k" : "d",
                     "k = " + shortNumber(spec.k) + ", d = " + shortNumber(spec.d) + " at tau = " +
                         shortNumber(spec.tau_s) + " s are stable only for steps below " + shortNumber(stable_step_s) +
                         " s (rk4): no controller runs faster than 1e-06 s");
  const JsonReader basis = root.object("basis");
  spec.basis.centers = basis.vector("centers");
  spec.basis.widths = basis.vector("widths", static_cast<int>(spec.basis.centers.size()));
  basis.finish();
  try {
    checkBasis(spec.basis);
  } catch (const std::invalid_argument& e) {
    throw root.error("basis", e.what());
  }
  spec.weights = readMatrix(root, "weights", D, spec.basis.size());
  const JsonReader demo = root.object("demo");
  spec.demo_start = demo.vector("start", static_cast<int>(D));
  spec.demo_goal = demo.vector("goal", static_cast<int>(D));
  demo.finish();
  // The fit report is optional: a hand-written skill has none.
  if (!root.has("fit")) {
    root.finish();
    return spec;
  }
  const JsonReader fit = root.object("fit");
  spec.fit.method = toString(common::readEnum(fit, "method", kFitMethodNames));
  spec.fit.regularization = fit.nonNegative("regularization");
  spec.fit.huber_delta = fit.nonNegative("huber_delta");
  spec.fit.smoothing_window_s = fit.nonNegative("smoothing_window_s");
  for (const JsonReader& d : fit.objects("demos")) {
    DemoFitReport report;
    report.source = d.string("source");
    report.samples = static_cast<int>(d.integerInRange("samples", 0, 1LL << 31));
    report.duration_s = d.nonNegative("duration_s");
    report.rmse_m = d.nonNegative("rmse_m");
    report.max_error_m = d.nonNegative("max_error_m");
    d.finish();
    spec.fit.demos.push_back(report);
  }
  const JsonReader solver = fit.object("solver");
  SolverReport& s = spec.fit.solver;
  s.termination = solver.string("termination");
  s.iterations = static_cast<int>(solver.integerInRange("iterations", 0, 1LL << 31));
  s.initial_cost = solver.nonNegative("initial_cost");
  s.final_cost = solver.nonNegative("final_cost");
  s.time_s = solver.nonNegative("time_s");
  s.parameters = static_cast<int>(solver.integerInRange("parameters", 0, 1LL << 31));
  s.residuals = static_cast<int>(solver.integerInRange("residuals", 0, 1LL << 31));
  s.linear_solver = solver.string("linear_solver");
  solver.finish();
  spec.fit.warnings = fit.strings("warnings");
  fit.finish();
  root.finish();
  return spec;
}

SkillSpec readSkillFile(const std::string& path) { return skillFromJson(common::readJsonFile(path), path); }

void writeSkillFile(const std::string& path, const SkillSpec& spec) {
  common::writeFileAtomic(path, skillToJson(spec).dump(2) + "\n");
}

}  // namespace dmp
