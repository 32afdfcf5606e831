#pragma once
// A scratch folder for running the harness as a user would, with mutated copies of the shipped files,
// and the check every robustness case makes: the exit status, one line naming the problem, and nothing
// left behind (the folder holds exactly what it held before the command).
#include <catch2/catch.hpp>

#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "common/json_file.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"
#include "support/paths.hpp"

namespace robustness {

namespace fs = std::filesystem;

inline std::string shipped(const std::string& relative) { return (fs::path(test_support::sourceDir()) / relative).string(); }

// Quoting for /bin/sh: one single-quoted word.
inline std::string sh(const std::string& word) {
  std::string out = "'";
  for (const char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

class Workspace {
 public:
  const fs::path& path() const { return dir_.path(); }
  std::string file(const std::string& name) const { return dir_.file(name); }
  std::string write(const std::string& name, const std::string& content) const {
    fs::create_directories((dir_.path() / name).parent_path());
    return dir_.write(name, content);
  }

  /// A copy of a shipped JSON file with `key.path=value` overrides (applied as --set does); the paths it
  /// names (world, tree, skills) made absolute so that the copy works from here.
  std::string jsonCopy(const std::string& shipped_file, const std::string& name,
                       const std::vector<std::string>& overrides = {}) const {
    common::Json doc = common::readJsonFile(shipped(shipped_file));
    const std::string base = shipped(shipped_file);
    for (const char* key : {"world", "tree"})
      if (doc.contains(key)) doc[key] = common::resolveRelativeTo(base, doc[key].get<std::string>());
    if (doc.contains("skills"))
      for (auto& [role, p] : doc["skills"].items()) p = common::resolveRelativeTo(base, p.get<std::string>());
    for (const auto& o : overrides) common::applyOverride(doc, o);
    return write(name, doc.dump(2));
  }

  /// Every path under the folder (files and folders, relative).
  std::set<std::string> listing() const {
    std::set<std::string> out;
    for (const auto& e : fs::recursive_directory_iterator(dir_.path())) out.insert(fs::relative(e.path(), dir_.path()).string());
    return out;
  }

  /// Runs `harness ARGS` with this folder as the working directory.
  test_support::CommandResult harness(const std::string& args) const {
    return test_support::runCommand("cd " + sh(dir_.path().string()) + " && " + sh(test_support::harnessExe()) + " " + args);
  }

  /// The contract for bad input: `status` (2 unless told), one line containing `fragment`, nothing left behind.
  void expectRefused(const std::string& args, const std::string& fragment, int status = 2) const {
    INFO("harness " << args);
    const auto before = listing();
    const auto r = harness(args);
    INFO(r.output);
    CHECK(r.exit_code == status);
    CHECK(std::count(r.output.begin(), r.output.end(), '\n') == 1);
    CHECK_THAT(r.output, Catch::Matchers::Contains(fragment));
    CHECK(r.output.find("internal error") == std::string::npos);
    CHECK(listing() == before);
  }

 private:
  test_support::TempDir dir_;
};

/// Shipped inputs, quoted for the shell.
inline const std::string kSkill = sh(shipped("experiments/skills/insert.json"));
inline const std::string kDemo = sh(shipped("experiments/demos/insert_1.csv"));

/// Flags that cut the shipped peg-ring experiment to one seed and one insertion.
inline const char* kTinyRun =
    "--seeds 1..1 --set trials.insertions=1 --set 'table.checkpoints=[0]' --set table.window=1 --quiet";

}  // namespace robustness
