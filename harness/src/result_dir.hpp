#pragma once
// Reading a result directory written by `harness run`: its summary.json and the task that wrote it.
#include <string>

#include "common/json_file.hpp"
#include "tasks/task.hpp"

namespace harness {

struct ResultSummary {
  common::Json summary;
  const tasks::Task* task = nullptr;  ///< found by the summary's "kind"
};

/// DIR/summary.json and its task. Throws common::InputError naming the path.
ResultSummary readResult(const std::string& dir);

/// The InputError for a summary of the right kind but the wrong shape, from the JSON error met reading it.
common::InputError malformedSummary(const std::string& summary_path, const common::Json::exception& e);

/// `render()`, whose reading of the summary at `summary_path` may meet a file of the right kind but the wrong
/// shape (a key missing, a wrong type): that is an InputError naming the file, not an internal error.
template <class Fn>
auto renderingSummary(const std::string& summary_path, Fn&& render) {
  try {
    return render();
  } catch (const common::Json::exception& e) {
    throw malformedSummary(summary_path, e);
  }
}

}  // namespace harness
