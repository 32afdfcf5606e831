// skill_harness._core: the harness's own functions for Python (the package's __init__.py is the public face and
// documents every call). Nothing here re-implements the harness: each binding calls the function behind the CLI
// command of the same name, and bad input raises skill_harness.InputError whose text is the CLI's one line
// (what `harness` prints after "harness: ").
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <chrono>
#include <sstream>

#include "common/input_error.hpp"
#include "common/json_file.hpp"
#include "dmp/demo.hpp"
#include "dmp/fit.hpp"
#include "dmp/rollout.hpp"
#include "dmp/skill_file.hpp"
#include "harness/batch/batch_runner.hpp"
#include "harness/commands.hpp"
#include "python_model.hpp"
#include "tasks/peg_ring/bls_policy.hpp"
#include "tasks/peg_ring/input_map.hpp"
#include "tasks/peg_ring/spec.hpp"

namespace py = pybind11;
using namespace skill_harness_py;

namespace {

py::object jsonToPython(const common::Json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

// Uninstalls the factory when the batch ends, whatever way: it holds a Python object.
struct FactoryGuard {
  ~FactoryGuard() { tasks::peg_ring::setCorrectionModelFactory({}); }
};

py::dict runBatch(const std::string& experiment, const std::string& out, const std::string& seeds, int jobs,
                  const std::vector<std::string>& overrides, bool resume, bool quiet, const std::string& record,
                  const py::object& policy) {
  harness::batch::BatchOptions b;
  b.record = tasks::parseRecordSelection(record);
  b.experiment_path = experiment;
  b.overrides = overrides;
  b.out_dir = out;
  if (!seeds.empty()) b.seeds = tasks::parseSeedRange(seeds);
  b.jobs = jobs;
  b.resume = resume;
  b.quiet = quiet;
  FactoryGuard guard;
  if (!policy.is_none())
    tasks::peg_ring::setCorrectionModelFactory([policy](const tasks::peg_ring::PolicySpec& spec, std::uint64_t seed) {
      return makePythonModel(policy, spec, seed);
    });
  // The GIL stays held: the runs are forked from this thread and call the policy on it (python_model.hpp).
  std::ostringstream progress;
  const harness::batch::BatchReport report = harness::batch::runBatch(b, quiet ? progress : std::cerr);
  const harness::batch::RunVerdict verdict = harness::batch::runVerdict(report);
  py::dict d;
  d["exit_code"] = verdict.exit_code;
  d["message"] = verdict.message;
  d["out_dir"] = report.out_dir;
  d["runs_total"] = report.runs_total;
  d["runs_resumed"] = report.runs_resumed;
  d["runs_executed"] = report.runs_executed;
  d["runs_failed"] = report.runs_failed;
  d["trials_executed"] = report.trials_executed;
  d["steps_executed"] = report.steps_executed;
  d["wall_time_s"] = report.wall_time_s;
  d["screen"] = harness::batch::reportScreen(report);
  d["summary"] = jsonToPython(report.summary);
  return d;
}

dmp::Demo demoFrom(const py::handle& item, std::size_t index) {
  if (py::isinstance<py::str>(item)) return dmp::readDemoCsv(item.cast<std::string>());
  // (t, position): t of n strictly increasing times (s), position n x D (m); checked as a CSV file would be.
  const auto pair = item.cast<std::pair<Eigen::VectorXd, Eigen::MatrixXd>>();
  dmp::Demo demo;
  demo.source = "demos[" + std::to_string(index) + "]";
  std::ostringstream csv;
  csv.precision(17);
  csv << "t";
  for (Eigen::Index c = 0; c < pair.second.cols(); ++c) csv << ",x" << c;
  csv << "\n";
  if (pair.first.size() != pair.second.rows())
    throw common::InputError({demo.source, 0, 0, ""}, "t has " + std::to_string(pair.first.size()) +
                                                          " samples and position " + std::to_string(pair.second.rows()) + " rows");
  for (Eigen::Index i = 0; i < pair.first.size(); ++i) {
    csv << pair.first(i);
    for (Eigen::Index c = 0; c < pair.second.cols(); ++c) csv << ',' << pair.second(i, c);
    csv << '\n';
  }
  return dmp::parseDemoCsv(csv.str(), demo.source);
}

dmp::SkillSpec fitSkill(const py::list& demos, const std::string& variant, const std::string& method, int basis,
                        double regularization, double huber) {
  dmp::FitOptions o;
  const auto v = common::parseEnum(dmp::kVariantNames, variant);
  if (!v) throw common::InputError({"", 0, 0, "variant"}, "expected one of " + common::enumChoices(dmp::kVariantNames) + ", found '" + variant + "'");
  const auto m = common::parseEnum(dmp::kFitMethodNames, method);
  if (!m) throw common::InputError({"", 0, 0, "method"}, "expected one of " + common::enumChoices(dmp::kFitMethodNames) + ", found '" + method + "'");
  o.variant = *v;
  o.method = *m;
  o.basis_count = basis;
  o.regularization = regularization;
  o.huber_delta = huber;
  std::vector<dmp::Demo> d;
  for (std::size_t i = 0; i < demos.size(); ++i) d.push_back(demoFrom(demos[i], i));
  if (d.empty()) throw common::InputError({"", 0, 0, "demos"}, "expected at least one demonstration");
  return dmp::fitSkill(d, o);
}

py::dict rollout(const dmp::SkillSpec& skill, const std::optional<Eigen::VectorXd>& start,
                 const std::optional<Eigen::VectorXd>& goal, const std::optional<Eigen::Vector2d>& scale, double tau_s,
                 double dt_s) {
  dmp::RolloutOptions o;
  o.start = start;
  o.goal = goal;
  if (scale) {
    o.scale_b = (*scale)(0);
    o.scale_c = (*scale)(1);
  }
  o.tau_s = tau_s;
  o.dt_s = dt_s;
  const dmp::Trajectory t = dmp::rolloutTrajectory(skill, o);
  py::dict d;
  d["t"] = t.t_s;
  d["position"] = Eigen::MatrixXd(t.position.transpose());
  d["velocity"] = Eigen::MatrixXd(t.velocity.transpose());
  d["columns"] = t.columns;
  d["warnings"] = t.warnings;
  return d;
}

// The C++ BLS policy's model for a run, for Python policies that wrap it or compare against it.
class BlsModel {
 public:
  BlsModel(const PolicyContext& context, const std::string& update) : policy_(specFor(context, update), context.seed) {}
  void fit(const Eigen::MatrixXd& wrenches, const Eigen::MatrixXd& corrections) { policy_.calibrate(samples(wrenches, corrections)); }
  void update(const Eigen::MatrixXd& wrenches, const Eigen::MatrixXd& corrections) { policy_.learn(samples(wrenches, corrections)); }
  Eigen::Vector2d predict(const Eigen::Matrix<double, 6, 1>& wrench) const { return *policy_.predictCorrection(wrench); }
  py::object toJson() const { return jsonToPython(policy_.model().toJson()); }
  int samplesLearned() const { return policy_.modelSamples(); }

 private:
  static tasks::peg_ring::PolicySpec specFor(const PolicyContext& context, const std::string& update) {
    tasks::peg_ring::PolicySpec s = context.spec;
    if (update == "greville") s.type = tasks::peg_ring::PolicyType::Bls;
    else if (update == "recursive_ridge") s.type = tasks::peg_ring::PolicyType::BlsRecursiveRidge;
    else throw common::InputError({"", 0, 0, "update"}, "expected one of greville, recursive_ridge, found '" + update + "'");
    return s;
  }
  static std::vector<tasks::peg_ring::LabelledSample> samples(const Eigen::MatrixXd& w, const Eigen::MatrixXd& c) {
    if (w.cols() != 6 || c.cols() != 2 || w.rows() != c.rows())
      throw common::InputError({"", 0, 0, "wrenches"}, "expected N x 6 wrenches and N x 2 corrections, found " +
                                                           std::to_string(w.rows()) + " x " + std::to_string(w.cols()) + " and " +
                                                           std::to_string(c.rows()) + " x " + std::to_string(c.cols()));
    std::vector<tasks::peg_ring::LabelledSample> s(static_cast<std::size_t>(w.rows()));
    for (Eigen::Index i = 0; i < w.rows(); ++i) s[static_cast<std::size_t>(i)] = {w.row(i).transpose(), c.row(i).transpose()};
    return s;
  }
  tasks::peg_ring::BlsPolicy policy_;
};

std::vector<tasks::peg_ring::LabelledSample> samplesOf(const Eigen::MatrixXd& w, const Eigen::MatrixXd& c) {
  std::vector<tasks::peg_ring::LabelledSample> s(static_cast<std::size_t>(w.rows()));
  for (Eigen::Index i = 0; i < w.rows(); ++i) s[static_cast<std::size_t>(i)] = {w.row(i).transpose(), c.row(i).transpose()};
  return s;
}

// Seconds per predict call, timed in C++ as the trial loop makes it: through the CorrectionModel seam into a
// Python policy, or straight into the C++ BLS policy. Both calibrated on the same samples first.
template <class Predict>
double secondsPerCall(int calls, Predict&& predict) {
  const auto t0 = std::chrono::steady_clock::now();
  volatile double sink = 0;  // keeps the calls from being optimized away
  for (int i = 0; i < calls; ++i) sink = sink + predict()(0);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / calls;
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "The harness's C++ functions; use the skill_harness package, which documents them.";
  py::register_exception<common::InputError>(m, "InputError", PyExc_ValueError);

  m.def("validate", &harness::validateFile, py::arg("path"));
  m.def(
      "table",
      [](const std::vector<std::string>& dirs, bool paper) {
        std::ostringstream s;
        harness::writeTables(s, dirs, paper);
        return s.str();
      },
      py::arg("dirs"), py::arg("paper") = false);
  m.def("compare", &harness::compareText, py::arg("dirs"), py::arg("against") = "");
  m.def("run_batch", &runBatch, py::arg("experiment"), py::arg("out"), py::arg("seeds"), py::arg("jobs"),
        py::arg("overrides"), py::arg("resume"), py::arg("quiet"), py::arg("record"), py::arg("policy"));
  m.def("read_text", &common::readTextFile, py::arg("path"));
  m.def(
      "die_with_parent",
      [](long parent) {
        // As the batch's runs do (process_pool.cpp): a process that outlives its parent would write on alone.
        ::prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (::getppid() != static_cast<pid_t>(parent)) ::_exit(1);
      },
      py::arg("parent"));

  py::class_<dmp::SkillSpec>(m, "Skill")
      .def_static("load", &dmp::readSkillFile, py::arg("path"))
      .def("save", [](const dmp::SkillSpec& s, const std::string& path) { dmp::writeSkillFile(path, s); }, py::arg("path"))
      .def("to_dict", [](const dmp::SkillSpec& s) { return jsonToPython(dmp::skillToJson(s)); })
      .def_property_readonly("weights", [](const dmp::SkillSpec& s) { return s.weights; });
  m.def("fit", &fitSkill, py::arg("demos"), py::arg("variant"), py::arg("method"), py::arg("basis"),
        py::arg("regularization"), py::arg("huber"));
  m.def("rollout", &rollout, py::arg("skill"), py::arg("start"), py::arg("goal"), py::arg("scale"), py::arg("tau"),
        py::arg("dt"));

  py::class_<PolicyContext>(m, "PolicyContext")
      .def_property_readonly("seed", [](const PolicyContext& c) { return c.seed; })
      .def_property_readonly("run_seed", [](const PolicyContext& c) { return c.spec.run_seed; })
      .def_property_readonly("inputs", [](const PolicyContext& c) { return c.spec.inputs; })
      .def_property_readonly("input_scaling", [](const PolicyContext& c) { return c.spec.input_scaling; })
      .def_property_readonly("tool_tip_in_sensor_m", [](const PolicyContext& c) { return c.spec.tool_tip_in_sensor_m; })
      .def_property_readonly("max_correction_m", [](const PolicyContext& c) { return c.spec.max_correction_m; })
      .def_property_readonly("search_radius_m", [](const PolicyContext& c) { return c.spec.search_radius_m; })
      .def_property_readonly("calibration_radius_m", [](const PolicyContext& c) { return c.spec.calibration_radius_m; })
      .def_property_readonly("bls", [](const PolicyContext& c) { return jsonToPython(bls::configToJson(c.spec.bls)); })
      .def(
          "map_inputs",
          [](const PolicyContext& c, const Eigen::Matrix<double, 6, 1>& wrench, const std::string& map) {
            const std::string name = map.empty() ? c.spec.inputs : map;
            tasks::peg_ring::InputMap which{};
            try {
              which = tasks::peg_ring::inputMapFromName(name);
            } catch (const std::invalid_argument&) {
              throw common::InputError({"", 0, 0, "map"}, "expected one of raw, tool_frame, contact_polar, found '" + name + "'");
            }
            return tasks::peg_ring::mapInputs(wrench, which, c.spec.input_scaling, c.spec.tool_tip_in_sensor_m);
          },
          py::arg("wrench"), py::arg("map") = "");

  m.def(
      "policy_context",
      [](const std::string& experiment, std::uint64_t seed) {
        return PolicyContext{tasks::peg_ring::loadPegRingSpec(experiment).policy, seed};
      },
      py::arg("experiment"), py::arg("seed") = 1);
  m.def(
      "time_predict_python",
      [](const py::object& policy, const PolicyContext& c, const Eigen::MatrixXd& w, const Eigen::MatrixXd& y,
         const Eigen::Matrix<double, 6, 1>& wrench, int calls) {
        const auto model = makePythonModel(policy, c.spec, c.seed);
        model->calibrate(samplesOf(w, y));
        return secondsPerCall(calls, [&] { return model->predict(wrench); });
      },
      py::arg("policy"), py::arg("context"), py::arg("wrenches"), py::arg("corrections"), py::arg("wrench"),
      py::arg("calls"));
  m.def(
      "time_predict_cpp",
      [](const PolicyContext& c, const Eigen::MatrixXd& w, const Eigen::MatrixXd& y,
         const Eigen::Matrix<double, 6, 1>& wrench, int calls) {
        tasks::peg_ring::PolicySpec spec = c.spec;
        spec.type = tasks::peg_ring::PolicyType::Bls;
        tasks::peg_ring::BlsPolicy policy(spec, c.seed);
        policy.calibrate(samplesOf(w, y));
        return secondsPerCall(calls, [&] { return *policy.predictCorrection(wrench); });
      },
      py::arg("context"), py::arg("wrenches"), py::arg("corrections"), py::arg("wrench"), py::arg("calls"));

  py::class_<BlsModel>(m, "BlsModel")
      .def(py::init<const PolicyContext&, const std::string&>(), py::arg("context"), py::arg("update") = "greville")
      .def("fit", &BlsModel::fit, py::arg("wrenches"), py::arg("corrections"))
      .def("update", &BlsModel::update, py::arg("wrenches"), py::arg("corrections"))
      .def("predict", &BlsModel::predict, py::arg("wrench"))
      .def("to_dict", &BlsModel::toJson)
      .def_property_readonly("samples", &BlsModel::samplesLearned);
}
