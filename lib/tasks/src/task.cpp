#include <cstdio>
#include <map>

#include "bt/factory.hpp"
#include "common/input_error.hpp"
#include "tasks/peg_ring/task.hpp"
#include "tasks/task.hpp"
#include "tasks/wiping/task.hpp"

namespace tasks {
namespace {

// Built in: the paper's two tasks. No static registration across translation units (a static library would
// drop it), no locking: tasks are registered before a batch starts, on one thread.
std::map<std::string, std::shared_ptr<const Task>>& registry() {
  static std::map<std::string, std::shared_ptr<const Task>> tasks = [] {
    std::map<std::string, std::shared_ptr<const Task>> m;
    for (auto t : {peg_ring::makeTask(), wiping::makeTask()}) m.emplace(t->name(), t);
    return m;
  }();
  return tasks;
}

}  // namespace

void Task::registerNodes(bt::Factory&) const {}

std::string runId(const std::string& group, std::uint64_t seed) {
  constexpr std::size_t kMaxGroupChars = 96;
  std::string name = group;
  if (group.size() > kMaxGroupChars) {
    std::uint64_t h = 1469598103934665603ULL;
    for (const unsigned char c : group) h = (h ^ c) * 1099511628211ULL;
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
    name = group.substr(0, kMaxGroupChars) + "~" + hex;
  }
  std::string id;
  for (const char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
                    c == '_' || c == '-' || c == '=';
    id += ok ? c : '_';
  }
  return (id.empty() ? "" : id + "-") + "seed" + std::to_string(seed);
}

const Task& findTask(const std::string& name, const std::string& where) {
  const auto it = registry().find(name);
  if (it != registry().end()) return *it->second;
  std::string known;
  for (const auto& n : taskNames()) known += (known.empty() ? "" : ", ") + n;
  throw common::InputError({where, 0, 0, "task"}, "unknown task '" + name + "' (known: " + known + ")");
}

const Task* findTaskBySummaryKind(const std::string& kind) {
  for (const auto& [name, task] : registry())
    if (task->summaryKind() == kind) return task.get();
  return nullptr;
}

void registerTask(std::shared_ptr<const Task> task) { registry()[task->name()] = std::move(task); }

std::vector<std::string> taskNames() {
  std::vector<std::string> names;
  for (const auto& [name, task] : registry()) names.push_back(name);
  return names;
}

}  // namespace tasks
