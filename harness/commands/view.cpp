// `harness view RESULT_DIR [--trial ID] --out FILE.html`: one self-contained page (no network, no other
// file) replaying the trials recorded by `harness run --record`, with the result's learning curve.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "../src/viewer_page.hpp"
#include "common/atomic_file.hpp"
#include "common/binary_file.hpp"
#include "common/json_file.hpp"
#include "common/path_probe.hpp"
#include "harness/commands.hpp"
#include "tasks/recording/trial_recording.hpp"

namespace harness {
namespace {

namespace fs = std::filesystem;
using common::Json;

std::string base64(const std::string& in) {
  static const char* const kDigits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < in.size(); i += 3) {
    const auto byte = [&](std::size_t k) { return k < in.size() ? static_cast<unsigned char>(in[k]) : 0u; };
    const unsigned v = byte(i) << 16 | byte(i + 1) << 8 | byte(i + 2);
    out += kDigits[(v >> 18) & 63];
    out += kDigits[(v >> 12) & 63];
    out += i + 1 < in.size() ? kDigits[(v >> 6) & 63] : '=';
    out += i + 2 < in.size() ? kDigits[v & 63] : '=';
  }
  return out;
}

struct RecordedTrial {
  std::string id;  ///< "<run-id>:<insertion>"
  std::string path;
  Json header;
};

// runs/<run-id>.i<NNN>.rec, in name order (= batch order of the run ids, then insertion).
std::vector<RecordedTrial> findTrials(const std::string& dir) {
  const fs::path runs = fs::path(dir) / "runs";
  std::vector<fs::path> files;
  for (const std::string& e : common::folderEntries(runs.string()))
    if (fs::path(e).extension() == ".rec" && common::isRegularFile(e)) files.emplace_back(e);
  std::sort(files.begin(), files.end());
  std::vector<RecordedTrial> trials;
  for (const auto& f : files) {
    const std::string stem = f.stem().string();  // <run-id>.i<NNN>
    const std::size_t dot = stem.rfind(".i");
    if (dot == std::string::npos) continue;
    trials.push_back({stem.substr(0, dot) + ":" + std::to_string(std::stoi(stem.substr(dot + 2))), f.string(), {}});
  }
  return trials;
}

// An id as given: "<run-id>:<insertion>", or "<seed>:<insertion>" when one run has that seed.
const RecordedTrial& pickTrial(const std::vector<RecordedTrial>& trials, const std::string& id, const std::string& dir) {
  for (const auto& t : trials)
    if (t.id == id) return t;
  const RecordedTrial* match = nullptr;
  int matches = 0;
  for (const auto& t : trials) {
    const std::string seed_id = std::to_string(t.header.at("seed").get<std::uint64_t>()) + ":" +
                                std::to_string(t.header.at("insertion").get<int>());
    if (seed_id == id) {
      match = &t;
      ++matches;
    }
  }
  if (matches == 1) return *match;
  std::string known;
  for (std::size_t i = 0; i < trials.size() && i < 5; ++i) known += (i ? ", " : "") + trials[i].id;
  throw common::InputError({dir, 0, 0, "--trial"},
                           matches > 1 ? "'" + id + "' names trials of several groups: give RUN_ID:INSERTION"
                                       : "no recorded trial '" + id + "'" +
                                             (trials.empty() ? " (none recorded: harness run --record)"
                                                             : " (recorded: " + known + (trials.size() > 5 ? ", ..." : "") + ")"));
}

std::string replaceOnce(std::string text, const std::string& what, const std::string& with) {
  const std::size_t at = text.find(what);
  if (at == std::string::npos) throw std::logic_error("viewer page template without " + what);
  return text.replace(at, what.size(), with);
}

void writeView(const std::string& dir, const std::string& trial_id, const std::string& out) {
  if (!common::isDirectory(dir)) throw common::InputError({dir, 0, 0, ""}, "not a result directory");
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<RecordedTrial> trials = findTrials(dir);
  for (auto& t : trials) t.header = tasks::readTrialRecording(t.path).header;
  if (!trial_id.empty()) trials = {pickTrial(trials, trial_id, dir)};
  Json data;
  const fs::path summary = fs::path(dir) / "summary.json";
  data["summary"] = common::pathExists(summary.string()) ? common::readJsonFile(summary.string()) : Json();
  data["trials"] = Json::array();
  for (const auto& t : trials) {
    const std::string bytes = common::readBinaryFile(t.path);
    tasks::decodeTrialRecording(bytes, t.path);  // every frame checked against the header before it is shown
    const Json& trial = t.header.at("trial");
    data["trials"].push_back({{"id", t.id},
                              {"task", t.header.value("task", "")},
                              {"policy", t.header.value("policy", "")},
                              {"attempts", trial.at("attempts")},
                              {"success", trial.at("success")},
                              {"data", base64(bytes)}});
  }
  std::string json = data.dump();
  // Inside <script>: "</" would end the element; "<\/" is the same JSON string.
  for (std::size_t at = json.find("</"); at != std::string::npos; at = json.find("</", at + 3)) json.insert(at + 1, "\\");
  std::string page = replaceOnce(viewerPageTemplate(), "@TITLE@", fs::path(dir).filename().string());
  page = replaceOnce(page, "@DATA@", json);
  common::writeFileAtomic(out, page);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%s: %zu recorded trial(s), %.0f kB, written in %.2f s\n", out.c_str(), trials.size(),
              static_cast<double>(page.size()) / 1024.0, s);
}

}  // namespace

void addViewCommand(CLI::App& app) {
  struct Options {
    std::string dir, trial, out;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("view", "Write a self-contained replay page (HTML) of a result's recorded trials");
  cmd->add_option("RESULT_DIR", opt->dir, "Result directory of `harness run --record ...`")->required();
  cmd->add_option("--trial", opt->trial, "Only this trial: RUN_ID:INSERTION or SEED:INSERTION (default: all recorded)");
  cmd->add_option("--out", opt->out, "The page to write (FILE.html)")->required();
  cmd->callback([opt] { writeView(opt->dir, opt->trial, opt->out); });
}

}  // namespace harness
