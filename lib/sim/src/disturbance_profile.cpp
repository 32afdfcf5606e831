#include "sim/disturbance_profile.hpp"

#include "common/enum_names.hpp"

namespace sim {
namespace {

constexpr common::EnumNames<Disturbance::Kind, 2> kDisturbanceKindNames{
    {{Disturbance::Kind::force, "force"}, {Disturbance::Kind::drag, "drag"}}};

}  // namespace

std::vector<Disturbance> parseDisturbanceProfile(const common::Json& document, const std::string& source) {
  if (!document.is_object()) throw common::InputError({source, 0, 0, ""}, "expected a JSON object");
  const common::JsonReader root(document, source);
  if (root.string("kind") != "disturbances")
    throw root.error("kind", "expected 'disturbances', found '" + root.string("kind") + "'");
  std::vector<Disturbance> out;
  for (const auto& e : root.objects("events")) {
    Disturbance d;
    d.kind = common::readEnum(e, "type", kDisturbanceKindNames);
    d.start_s = e.nonNegative("start_s");
    d.duration_s = e.positive("duration_s");
    d.torque_nm = e.vector("torque_nm", 3, Eigen::Vector3d::Zero());
    if (d.kind == Disturbance::Kind::force) {
      d.force_n = e.vector("force_n", 3);
    } else {
      d.displacement_m = e.vector("displacement_m", 3);
      d.drag_stiffness_n_per_m = e.positive("stiffness_n_per_m", d.drag_stiffness_n_per_m);
    }
    e.finish();
    out.push_back(d);
  }
  root.finish();
  return out;
}

std::vector<Disturbance> loadDisturbanceProfile(const std::string& path) {
  return parseDisturbanceProfile(common::readJsonFile(path), path);
}

}  // namespace sim
