// Experiment files (kind "experiment") exactly as `harness run` and `harness validate` check them before
// anything runs (harness/src/batch/run_plan.cpp): the document and its world (tasks::loadExperimentSource),
// then the base and every sweep point through the task's parser (world, tree, skills and every file they
// name). Nothing is run.
//
// The input is written to a scratch folder laid out so that the shipped experiments' relative paths
// resolve (experiments/*.json use ../worlds and trees/, experiments/*/*.json use ../../worlds and ../trees).
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "fuzz_support.hpp"
#include "tasks/task.hpp"

namespace {

namespace fs = std::filesystem;

// Removed again when the fuzzer exits (a crash leaves it, under the crashing process's pid).
struct Scratch {
  fs::path root = fs::temp_directory_path() / ("skill_fuzz_experiment." + std::to_string(getpid()));
  std::string experiment;

  Scratch() {
    const fs::path source(SKILL_SOURCE_DIR);
    fs::remove_all(root);
    const fs::path sub = root / "experiments" / "sub";
    fs::create_directories(sub);
    fs::create_directory_symlink(source / "worlds", root / "worlds");
    fs::create_directory_symlink(source / "worlds", root / "experiments" / "worlds");
    for (const char* dir : {"trees", "skills", "demos"}) {
      fs::create_directory_symlink(source / "experiments" / dir, root / "experiments" / dir);
      fs::create_directory_symlink(source / "experiments" / dir, sub / dir);
    }
    experiment = (sub / "fuzz.json").string();
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(root, ec);
  }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const Scratch scratch;
  const std::string& path = scratch.experiment;
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                               static_cast<std::streamsize>(size));
  fuzz::acceptsOrRejects([&] {
    const tasks::ExperimentSource source = tasks::loadExperimentSource(path);
    const tasks::Task& task = tasks::findTask(tasks::experimentTask(source), path);
    const auto base = task.parse(source);
    const std::vector<tasks::SweepPoint> points = tasks::expandSweep(base->header.sweep);
    if (points.size() > 64) return;  // each point's parse is what is fuzzed, not the product's size
    for (const tasks::SweepPoint& point : points)
      if (!point.assignments.empty()) (void)task.parse(tasks::sourceForPoint(source, point));
  });
  return 0;
}
