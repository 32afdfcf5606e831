#include "tasks/peg_ring/record_json.hpp"
#include "tasks/task.hpp"

#include <stdexcept>

namespace tasks::peg_ring {
namespace {

using common::Json;

template <typename Derived>
Json vec(const Eigen::MatrixBase<Derived>& v) {
  Json a = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v(i));
  return a;
}

template <int N>
Eigen::Matrix<double, N, 1> vecFrom(const Json& j) {
  if (!j.is_array() || j.size() != N) throw std::runtime_error("expected an array of " + std::to_string(N) + " numbers");
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) v(i) = j.at(static_cast<std::size_t>(i)).get<double>();
  return v;
}

Json toJson(const AttemptRecord& a) {
  Json j = {{"point_m", vec(a.point_m)},
            {"wrench", vec(a.wrench)},
            {"contact", a.contact},
            {"detected_success", a.detected_success},
            {"wrench_distance_n", a.wrench_distance_n},
            {"inserted", a.inserted},
            {"insertion_depth_m", a.insertion_depth_m},
            {"ring_center_m", vec(a.ring_center_m)},
            {"end_time_s", a.end_time_s}};
  if (a.has_next) j["next_point_m"] = vec(a.next_point_m);
  if (a.has_prediction) j["prediction_m"] = vec(a.prediction_m);
  if (!a.flange_error_m.isZero()) j["flange_error_m"] = vec(a.flange_error_m);
  if (a.disturbed) j["disturbed"] = true;
  if (a.tracking_max_m > 0) j["tracking_max_m"] = a.tracking_max_m;
  if (a.tracking_at_contact_m > 0) j["tracking_at_contact_m"] = a.tracking_at_contact_m;
  return j;
}

AttemptRecord attemptFromJson(const Json& j) {
  AttemptRecord a;
  a.point_m = vecFrom<2>(j.at("point_m"));
  a.wrench = vecFrom<6>(j.at("wrench"));
  a.contact = j.at("contact").get<bool>();
  a.detected_success = j.at("detected_success").get<bool>();
  a.wrench_distance_n = j.at("wrench_distance_n").get<double>();
  a.inserted = j.at("inserted").get<bool>();
  a.insertion_depth_m = j.at("insertion_depth_m").get<double>();
  a.ring_center_m = vecFrom<2>(j.at("ring_center_m"));
  a.end_time_s = j.at("end_time_s").get<double>();
  if (j.contains("next_point_m")) {
    a.has_next = true;
    a.next_point_m = vecFrom<2>(j.at("next_point_m"));
  }
  if (j.contains("prediction_m")) {
    a.has_prediction = true;
    a.prediction_m = vecFrom<2>(j.at("prediction_m"));
  }
  if (j.contains("flange_error_m")) a.flange_error_m = vecFrom<3>(j.at("flange_error_m"));
  if (j.contains("disturbed")) a.disturbed = j.at("disturbed").get<bool>();
  if (j.contains("tracking_max_m")) a.tracking_max_m = j.at("tracking_max_m").get<double>();
  if (j.contains("tracking_at_contact_m")) a.tracking_at_contact_m = j.at("tracking_at_contact_m").get<double>();
  return a;
}

Json toJson(const Grasp& g) { return {{"offset_m", vec(g.offset_m)}, {"tilt_rad", vec(g.tilt_rad)}}; }

Grasp graspFromJson(const Json& j) { return {vecFrom<2>(j.at("offset_m")), vecFrom<2>(j.at("tilt_rad"))}; }

}  // namespace

std::string runId(const std::string& group, std::uint64_t seed) { return tasks::runId(group, seed); }

Json toJson(const RunHeader& h) {
  Json cal = Json::array();
  for (const auto& c : h.calibration) cal.push_back({{"point_m", vec(c.point_m)}, {"wrench", vec(c.wrench)}});
  Json j = {{"record", "header"},
            {"experiment", h.experiment},
            {"group", h.group},
            {"run_id", h.run_id},
            {"seed", h.seed},
            {"policy", h.policy},
            {"calibration", cal},
            {"success_wrench", vec(h.success_wrench)},
            {"calibration_steps", h.calibration_steps},
            {"calibration_sim_time_s", h.calibration_sim_time_s}};
  if (!h.calibration_grasp.isZero()) j["calibration_grasp"] = toJson(h.calibration_grasp);
  return j;
}

Json toJson(const TrialRecord& t) {
  Json attempts = Json::array();
  for (const auto& a : t.attempt_log) attempts.push_back(toJson(a));
  Json events = Json::array();
  for (const auto& e : t.disturbances)
    events.push_back({{"type", e.type}, {"attempt", e.attempt}, {"time_s", e.time_s}, {"vector", vec(e.vector)}});
  Json j = {{"record", "trial"},
            {"insertion", t.insertion},
            {"ring_center_m", vec(t.ring_center_m)},
            {"start_point_m", vec(t.start_point_m)},
            {"success", t.success},
            {"inserted", t.inserted},
            {"attempts", t.attempts},
            {"attempt_log", attempts},
            {"disturbances", events},
            {"model_samples", t.model_samples},
            {"steps", t.steps},
            {"sim_time_s", t.sim_time_s}};
  if (!t.grasp.isZero()) j["grasp"] = toJson(t.grasp);
  if (t.model_new_directions > 0) j["model_new_directions"] = t.model_new_directions;
  if (t.located) j["located_centre_m"] = vec(t.located_centre_m);
  if (t.locate_failed) j["locate_failed"] = true;
  if (t.located || t.locate_failed) j["locate_time_s"] = t.locate_time_s;
  if (!t.error.empty()) j["error"] = t.error;
  return j;
}

RunHeader headerFromJson(const Json& j) {
  RunHeader h;
  h.experiment = j.at("experiment").get<std::string>();
  h.group = j.at("group").get<std::string>();
  h.run_id = j.at("run_id").get<std::string>();
  h.seed = j.at("seed").get<std::uint64_t>();
  h.policy = j.at("policy").get<std::string>();
  for (const auto& c : j.at("calibration"))
    h.calibration.push_back({vecFrom<2>(c.at("point_m")), vecFrom<6>(c.at("wrench"))});
  h.success_wrench = vecFrom<6>(j.at("success_wrench"));
  h.calibration_steps = j.at("calibration_steps").get<long long>();
  h.calibration_sim_time_s = j.at("calibration_sim_time_s").get<double>();
  if (j.contains("calibration_grasp")) h.calibration_grasp = graspFromJson(j.at("calibration_grasp"));
  return h;
}

TrialRecord trialFromJson(const Json& j) {
  TrialRecord t;
  t.insertion = j.at("insertion").get<int>();
  t.ring_center_m = vecFrom<2>(j.at("ring_center_m"));
  t.start_point_m = vecFrom<2>(j.at("start_point_m"));
  t.success = j.at("success").get<bool>();
  t.inserted = j.at("inserted").get<bool>();
  t.attempts = j.at("attempts").get<int>();
  for (const auto& a : j.at("attempt_log")) t.attempt_log.push_back(attemptFromJson(a));
  for (const auto& e : j.at("disturbances"))
    t.disturbances.push_back({e.at("type").get<std::string>(), e.at("attempt").get<int>(),
                              e.at("time_s").get<double>(), vecFrom<3>(e.at("vector"))});
  t.model_samples = j.at("model_samples").get<int>();
  t.steps = j.at("steps").get<long long>();
  t.sim_time_s = j.at("sim_time_s").get<double>();
  if (j.contains("grasp")) t.grasp = graspFromJson(j.at("grasp"));
  if (j.contains("model_new_directions")) t.model_new_directions = j.at("model_new_directions").get<int>();
  if (j.contains("located_centre_m")) {
    t.located = true;
    t.located_centre_m = vecFrom<2>(j.at("located_centre_m"));
  }
  if (j.contains("locate_failed")) t.locate_failed = j.at("locate_failed").get<bool>();
  if (j.contains("locate_time_s")) t.locate_time_s = j.at("locate_time_s").get<double>();
  if (j.contains("error")) t.error = j.at("error").get<std::string>();
  return t;
}

RunLog readRunLog(const std::string& path) {
  const std::string text = common::readTextFile(path);
  RunLog log;
  bool have_header = false;
  std::size_t pos = 0;
  int line_no = 0;
  while (pos < text.size()) {
    const std::size_t end = text.find('\n', pos);
    ++line_no;
    const bool last = end == std::string::npos;
    const std::string line = text.substr(pos, last ? std::string::npos : end - pos);
    pos = last ? text.size() : end + 1;
    if (line.empty()) continue;
    try {
      const Json j = Json::parse(line);
      const std::string kind = j.at("record").get<std::string>();
      if (kind == "header") {
        log.header = headerFromJson(j);
        have_header = true;
      } else if (kind == "trial") {
        log.trials.push_back(trialFromJson(j));
      } else {
        throw std::runtime_error("unknown record '" + kind + "'");
      }
    } catch (const std::exception& e) {
      // A line without its newline is a write cut short by a kill: drop it, the trial is redone.
      if (last) {
        log.torn_tail = true;
        break;
      }
      throw common::InputError({path, line_no, 0, ""}, std::string("malformed run record: ") + e.what());
    }
  }
  if (!have_header) throw common::InputError({path, 0, 0, ""}, "run log has no header record");
  return log;
}

RunLogWriter::RunLogWriter(const std::string& path) : path_(path), out_(path, std::ios::app | std::ios::binary) {
  if (!out_) throw std::runtime_error("cannot open run log for appending: " + path);
}

void RunLogWriter::write(const RunHeader& header) { line(toJson(header)); }
void RunLogWriter::write(const TrialRecord& trial) { line(toJson(trial)); }

void RunLogWriter::line(const Json& j) {
  out_ << j.dump() << '\n';
  out_.flush();
  if (!out_) throw std::runtime_error("write failed: " + path_);
}

}  // namespace tasks::peg_ring
