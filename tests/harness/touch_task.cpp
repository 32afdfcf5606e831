#include "touch_task.hpp"

#include <csignal>
#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>
#include <thread>

#include "common/json_file.hpp"
#include "common/random.hpp"
#include "sim/world.hpp"
#include "sim/world_spec.hpp"

namespace touch_test {
namespace {

using common::Json;

struct TouchSpec : tasks::TaskSpec {
  int trials = 3;
  double speed_m_per_s = 0.05, threshold_n = 2.0, start_height_m = 0.005, timeout_s = 1.0;
  Eigen::Vector2d region_min_m{0.15, -0.2}, region_max_m{0.25, 0.2};
  int error_trial = -1;
  std::string throw_in_group, crash_in_group;
  int trial_sleep_ms = 0;
  sim::WorldSpec world;
};

const TouchSpec& specOf(const tasks::TaskSpec& s) { return static_cast<const TouchSpec&>(s); }

Json trialRecord(const TouchSpec& spec, std::uint64_t seed, int trial) {
  const std::uint64_t s = common::mixSeed(seed, static_cast<std::uint64_t>(trial));
  common::Random rng(common::mixSeed(s, 1));
  const Eigen::Vector2d xy(rng.uniform(spec.region_min_m.x(), spec.region_max_m.x()),
                           rng.uniform(spec.region_min_m.y(), spec.region_max_m.y()));
  sim::World world(spec.world, s);
  const double top = spec.world.table.top_z_m;
  Eigen::Isometry3d pad = Eigen::Isometry3d::Identity();
  pad.translation() << xy.x(), xy.y(), top + spec.start_height_m;
  world.resetFlange(pad * world.flangeToToolTip().inverse());
  Json rec = {{"record", "trial"}, {"trial", trial}, {"x_m", xy.x()}, {"y_m", xy.y()}, {"contact", false},
              {"contact_z_m", nullptr}, {"force_n", 0.0}, {"error", ""}};
  try {
    while (world.time_s() < spec.timeout_s) {
      pad.translation().z() -= spec.speed_m_per_s * spec.world.dt_s;
      world.commandFlangePose(pad * world.flangeToToolTip().inverse());
      world.step();
      const double f = world.sensorWrench().head<3>().norm();
      if (f > spec.threshold_n) {
        rec["contact"] = true;
        rec["contact_z_m"] = world.toolTipPose().translation().z() - top;
        rec["force_n"] = f;
        break;
      }
    }
  } catch (const sim::PhysicsError& e) {
    rec["error"] = e.what();
  }
  if (trial == spec.error_trial) rec["error"] = "injected trial error";
  rec["steps"] = world.stepCount();
  rec["sim_time_s"] = world.time_s();
  return rec;
}

class TouchTask final : public tasks::Task {
 public:
  std::string name() const override { return "touch"; }
  std::string summaryKind() const override { return "touch_summary"; }

  std::shared_ptr<const tasks::TaskSpec> parse(const tasks::ExperimentSource& source) const override {
    const common::JsonReader r(source.experiment, source.path);
    auto s = std::make_shared<TouchSpec>();
    s->header = tasks::parseExperimentHeader(r, source, {"touch", {}, false, 3});
    if (r.has("touch")) {
      const auto t = r.object("touch");
      s->trials = static_cast<int>(t.integerInRange("trials", 1, 1000, s->trials));
      s->speed_m_per_s = t.inRange("speed_m_per_s", 1e-3, 1.0, s->speed_m_per_s);
      s->threshold_n = t.inRange("threshold_n", 0.01, 100.0, s->threshold_n);
      s->start_height_m = t.inRange("start_height_m", 0.0, 0.2, s->start_height_m);
      s->timeout_s = t.inRange("timeout_s", 0.01, 60.0, s->timeout_s);
      s->region_min_m = t.vector("region_min_m", 2, s->region_min_m);
      s->region_max_m = t.vector("region_max_m", 2, s->region_max_m);
      t.finish();
    }
    if (r.has("faults")) {
      const auto f = r.object("faults");
      s->error_trial = static_cast<int>(f.integerInRange("error_trial", -1, 1000, -1));
      s->throw_in_group = f.string("throw_in_group", "");
      s->crash_in_group = f.string("crash_in_group", "");
      s->trial_sleep_ms = static_cast<int>(f.integerInRange("trial_sleep_ms", 0, 10000, 0));
      f.finish();
    }
    r.finish();
    s->world = sim::parseWorldSpec(source.world, source.world_path);
    return s;
  }

  std::string defaultGroupName(const tasks::TaskSpec&) const override { return "touch"; }
  int trialsPerRun(const tasks::TaskSpec& spec) const override { return specOf(spec).trials; }

  void run(const tasks::RunRequest& req) const override {
    const TouchSpec& spec = specOf(req.spec);
    std::ofstream log(req.log_path, std::ios::binary);
    log << Json{{"record", "header"}, {"run_id", req.run_id}, {"group", req.group}, {"seed", req.seed}}.dump() << '\n'
        << std::flush;
    for (int i = 0; i < spec.trials; ++i) {
      if (i == 1 && req.group == spec.throw_in_group) throw std::runtime_error("injected run failure");
      if (i == 1 && req.group == spec.crash_in_group) std::raise(SIGSEGV);
      const Json rec = trialRecord(spec, req.seed, i);
      std::this_thread::sleep_for(std::chrono::milliseconds(spec.trial_sleep_ms));
      log << rec.dump() << '\n' << std::flush;
      req.trial_done(!rec.at("error").get<std::string>().empty());
    }
  }

  tasks::LogStatus inspectLog(const std::string& path) const override {
    tasks::LogStatus st;
    const std::string text = common::readTextFile(path);
    std::size_t begin = 0;
    for (int line = 1; begin < text.size(); ++line) {
      const std::size_t end = text.find('\n', begin);
      if (end == std::string::npos) {
        st.torn_tail = true;
        break;
      }
      const Json j = common::parseJsonText(text.substr(begin, end - begin), path);
      begin = end + 1;
      if (line == 1) {
        st.header = true;
        st.run_id = j.at("run_id").get<std::string>();
        st.seed = j.at("seed").get<std::uint64_t>();
        continue;
      }
      if (j.at("trial").get<int>() != st.trials)
        throw common::InputError({path, line, 0, "trial"}, "trial records out of order");
      ++st.trials;
      st.trial_errors += j.at("error").get<std::string>().empty() ? 0 : 1;
      st.steps += j.at("steps").get<long long>();
      st.sim_time_s += j.at("sim_time_s").get<double>();
    }
    return st;
  }

  Json summarize(const tasks::TaskSpec& base, const std::vector<tasks::GroupLogs>& groups) const override {
    Json out = Json::array();
    for (const auto& g : groups) {
      long long trials = 0, errors = 0, contacts = 0;
      double z_sum = 0;
      Json seeds = Json::array();
      for (const auto& p : g.log_paths) {
        std::istringstream in(common::readTextFile(p));
        std::string line;
        std::getline(in, line);
        seeds.push_back(common::parseJsonText(line, p).at("seed"));
        while (std::getline(in, line)) {
          if (in.eof()) break;  // a torn last line (no newline) is not a record
          const Json j = common::parseJsonText(line, p);
          ++trials;
          errors += j.at("error").get<std::string>().empty() ? 0 : 1;
          if (j.at("contact").get<bool>()) {
            ++contacts;
            z_sum += j.at("contact_z_m").get<double>();
          }
        }
      }
      out.push_back({{"name", g.name}, {"assignments", g.assignments}, {"seeds", seeds}, {"trials", trials},
                     {"errors", errors}, {"contact_rate", trials ? double(contacts) / double(trials) : 0.0},
                     {"mean_contact_z_m", contacts ? z_sum / double(contacts) : 0.0}});
    }
    return {{"kind", "touch_summary"}, {"experiment", base.header.name}, {"groups", out}};
  }

  std::string table(const Json& summary, bool) const override {
    std::ostringstream s;
    s << "| group | trials | contact rate | mean contact height (m) |\n|---|---|---|---|\n";
    for (const auto& g : summary.at("groups"))
      s << "| " << g.at("name").get<std::string>() << " | " << g.at("trials") << " | " << g.at("contact_rate") << " | "
        << g.at("mean_contact_z_m") << " |\n";
    return s.str();
  }
  std::string compare(const std::vector<std::string>&, const std::vector<Json>& summaries) const override {
    std::string s;
    for (const auto& j : summaries) s += table(j, false);
    return s;
  }
  std::vector<std::string> plot(const std::string&, const Json&) const override { return {}; }
};

}  // namespace

void registerTouchTask() {
  static const bool once = [] {
    tasks::registerTask(std::make_shared<TouchTask>());
    return true;
  }();
  (void)once;
}

}  // namespace touch_test
