#pragma once
// The peg-ring CorrectionModel that forwards to a Python object (policy.type "external"), and the context a
// Python policy is handed at the start of each run. Called with the GIL held: the batch runner forks its runs
// from the thread that called skill_harness.run (which holds the GIL throughout), so each run's child process
// continues on that thread, holding the GIL too, with no other thread to wait for.
#include <pybind11/pybind11.h>

#include <cstdint>
#include <memory>

#include "tasks/peg_ring/external_policy.hpp"

namespace skill_harness_py {

/// What a Python policy learns about its run (begin_run's argument): the policy's seed, the experiment's policy
/// section, and the input maps of the C++ policies.
struct PolicyContext {
  tasks::peg_ring::PolicySpec spec;
  std::uint64_t seed = 0;
};

/// Forwards calibrate / predict / update to `policy`; a Python exception becomes a std::runtime_error carrying the
/// method's name and the traceback, which fails the run (its error in summary.json), not the batch.
std::unique_ptr<tasks::peg_ring::CorrectionModel> makePythonModel(pybind11::object policy,
                                                                  const tasks::peg_ring::PolicySpec& spec,
                                                                  std::uint64_t seed);

/// The traceback text of the Python exception in `e` ("Traceback ...\nValueError: ...").
std::string tracebackText(pybind11::error_already_set& e);

}  // namespace skill_harness_py
