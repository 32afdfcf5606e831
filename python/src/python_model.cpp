#include "python_model.hpp"

#include <pybind11/numpy.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace py = pybind11;
using tasks::peg_ring::LabelledSample;
using tasks::peg_ring::Wrench;

namespace skill_harness_py {
namespace {

// N x 6 wrenches and N x 2 corrections of labelled samples, as fresh NumPy arrays (the policy may keep them).
std::pair<py::array_t<double>, py::array_t<double>> toArrays(const std::vector<LabelledSample>& samples) {
  const auto n = static_cast<py::ssize_t>(samples.size());
  py::array_t<double> wrenches({n, py::ssize_t{6}}), corrections({n, py::ssize_t{2}});
  auto w = wrenches.mutable_unchecked<2>();
  auto c = corrections.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < n; ++i) {
    const LabelledSample& s = samples[static_cast<std::size_t>(i)];
    for (py::ssize_t k = 0; k < 6; ++k) w(i, k) = s.wrench(k);
    for (py::ssize_t k = 0; k < 2; ++k) c(i, k) = s.correction_m(k);
  }
  return {wrenches, corrections};
}

class PythonModel final : public tasks::peg_ring::CorrectionModel {
 public:
  PythonModel(py::object policy, const tasks::peg_ring::PolicySpec& spec, std::uint64_t seed)
      : policy_(std::move(policy)) {
    if (py::hasattr(policy_, "begin_run")) call("begin_run", [&] { policy_.attr("begin_run")(PolicyContext{spec, seed}); });
  }

  void calibrate(const std::vector<LabelledSample>& samples) override {
    call("calibrate", [&] {
      const auto arrays = toArrays(samples);
      policy_.attr("calibrate")(arrays.first, arrays.second);
    });
  }

  Eigen::Vector2d predict(const Wrench& wrench) override {
    Eigen::Vector2d out;
    call("predict", [&] {
      // A new array per call: a policy may keep the one it was given.
      py::array_t<double> w(py::ssize_t{6});
      std::copy(wrench.data(), wrench.data() + 6, w.mutable_data());
      const py::array_t<double, py::array::c_style | py::array::forcecast> r(policy_.attr("predict")(w));
      if (r.size() != 2)
        throw std::runtime_error("predict returned " + std::to_string(r.size()) +
                                 " numbers; expected a correction of 2 (x, y in metres)");
      out = Eigen::Vector2d(r.data()[0], r.data()[1]);
    });
    if (!out.allFinite()) throw std::runtime_error("python policy: predict returned a correction that is not finite");
    return out;
  }

  void update(const std::vector<LabelledSample>& samples) override {
    if (!py::hasattr(policy_, "update")) return;  // a policy that never learns
    call("update", [&] {
      const auto arrays = toArrays(samples);
      policy_.attr("update")(arrays.first, arrays.second);
    });
  }

  void endInsertion(bool succeeded, const std::vector<tasks::peg_ring::AttemptObservation>& attempts) override {
    if (!py::hasattr(policy_, "end_insertion")) return;
    call("end_insertion", [&] {
      const auto n = static_cast<py::ssize_t>(attempts.size());
      py::array_t<double> wrenches({n, py::ssize_t{6}});
      auto w = wrenches.mutable_unchecked<2>();
      for (py::ssize_t i = 0; i < n; ++i)
        for (py::ssize_t k = 0; k < 6; ++k) w(i, k) = attempts[static_cast<std::size_t>(i)].wrench(k);
      policy_.attr("end_insertion")(succeeded, wrenches);
    });
  }

 private:
  template <class F>
  void call(const char* method, F&& f) {
    try {
      f();
    } catch (py::error_already_set& e) {
      throw std::runtime_error(std::string("python policy: ") + method + " raised\n" + tracebackText(e));
    } catch (const py::cast_error& e) {
      throw std::runtime_error(std::string("python policy: ") + method + ": " + e.what());
    }
  }

  py::object policy_;
};

}  // namespace

std::string tracebackText(py::error_already_set& e) {
  try {
    const py::object lines =
        py::module_::import("traceback").attr("format_exception")(e.type(), e.value(), e.trace());
    std::string text = py::str("").attr("join")(lines).cast<std::string>();
    while (!text.empty() && text.back() == '\n') text.pop_back();
    return text;
  } catch (py::error_already_set&) {
    return e.what();
  }
}

std::unique_ptr<tasks::peg_ring::CorrectionModel> makePythonModel(py::object policy,
                                                                  const tasks::peg_ring::PolicySpec& spec,
                                                                  std::uint64_t seed) {
  return std::make_unique<PythonModel>(std::move(policy), spec, seed);
}

}  // namespace skill_harness_py
