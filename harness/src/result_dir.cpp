#include "result_dir.hpp"

#include <filesystem>

#include "common/path_probe.hpp"

namespace harness {

ResultSummary readResult(const std::string& dir) {
  const std::string path = (std::filesystem::path(dir) / "summary.json").string();
  if (!common::isDirectory(dir)) throw common::InputError({dir, 0, 0, ""}, "not a result directory");
  ResultSummary r;
  r.summary = common::readJsonFile(path);
  const auto kind = r.summary.is_object() ? r.summary.find("kind") : r.summary.end();
  if (kind != r.summary.end() && kind->is_string()) r.task = tasks::findTaskBySummaryKind(kind->get<std::string>());
  if (!r.task || !r.summary.contains("groups"))
    throw common::InputError({path, 0, 0, "kind"}, "expected a result summary written by harness run");
  return r;
}

common::InputError malformedSummary(const std::string& summary_path, const common::Json::exception& e) {
  return common::InputError({summary_path, 0, 0, ""},
                            "not a summary written by harness run: " + common::describeJsonShapeError(e));
}

}  // namespace harness
