// `harness tree TREE.xml [--main ID] [--png FILE] [--dot FILE] [--trace TRACE.jsonl]`: builds the tree against the
// nodes of one task (so a typo in a node ID or port is caught before a batch runs) and draws it.
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "bt/bt.hpp"
#include "common/atomic_file.hpp"
#include "common/input_error.hpp"
#include "common/path_probe.hpp"
#include "harness/commands.hpp"
#include "tasks/node_registry.hpp"

extern char** environ;

namespace harness {
namespace {

/// Runs graphviz `dot -Tpng` on `dot_path`; the PNG appears at `png_path` whole or not at all.
void renderPng(const std::string& dot_path, const std::string& png_path) {
  const std::string tmp = png_path + ".tmp." + std::to_string(::getpid());
  std::string argv0 = "dot", a1 = "-Tpng", a2 = "-o", a3 = tmp, a4 = dot_path;
  char* argv[] = {argv0.data(), a1.data(), a2.data(), a3.data(), a4.data(), nullptr};
  pid_t pid = 0;
  if (const int err = ::posix_spawnp(&pid, "dot", nullptr, nullptr, argv, environ); err != 0)
    throw std::runtime_error(std::string("cannot run graphviz 'dot': ") + std::strerror(err));
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw std::runtime_error(std::string("waiting for graphviz: ") + std::strerror(errno));
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error("graphviz 'dot' failed on " + dot_path);
  }
  if (std::rename(tmp.c_str(), png_path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error(png_path + ": " + std::strerror(errno));
  }
}

/// Output paths are flags: a missing directory is the user's to fix (exit 2), not an internal error.
void checkOutputPath(const std::string& path, const char* flag) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (!parent.empty() && !common::isDirectory(parent.string()))
    throw common::InputError({"", 0, 0, flag}, "directory '" + parent.string() + "' of '" + path + "' does not exist");
}

}  // namespace

void addTreeCommand(CLI::App& app) {
  struct Options {
    std::string tree, png, dot, trace, main;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("tree", "Validate a behavior tree file; render it with graphviz");
  cmd->add_option("TREE", opt->tree, "BehaviorTree.CPP v4 XML file")->required();
  cmd->add_option("--png", opt->png, "Write a picture of the tree (paper Table I symbols)");
  cmd->add_option("--dot", opt->dot, "Write the graphviz source of the picture");
  cmd->add_option("--trace", opt->trace, "Tick trace (JSON Lines) to color the picture by");
  cmd->add_option("--main", opt->main, "ID of the <BehaviorTree> to build (default: main_tree_to_execute, else the only tree)");
  cmd->callback([opt] {
    if (!opt->png.empty()) checkOutputPath(opt->png, "--png");
    if (!opt->dot.empty()) checkOutputPath(opt->dot, "--dot");
    tasks::validateTreeFile(opt->tree, opt->main);
    bt::Factory factory;
    tasks::registerTaskNodes(factory);
    const bt::Tree tree = factory.createTreeFromFile(opt->tree, opt->main);
    std::map<std::string, bt::NodeTraceStats> stats;
    if (!opt->trace.empty()) stats = bt::readTraceSummary(opt->trace);
    const std::string dot = bt::toDot(tree, opt->trace.empty() ? nullptr : &stats);
    if (!opt->dot.empty()) common::writeFileAtomic(opt->dot, dot);
    if (!opt->png.empty()) {
      const std::string dot_path = opt->png + ".dot.tmp." + std::to_string(::getpid());
      common::writeFileAtomic(dot_path, dot);
      try {
        renderPng(dot_path, opt->png);
      } catch (...) {
        std::remove(dot_path.c_str());
        throw;
      }
      std::remove(dot_path.c_str());
    }
    std::cout << opt->tree << ": ok (main tree " << tree.mainTreeId() << ", " << tree.nodes().size() << " nodes)\n";
  });
}

}  // namespace harness
