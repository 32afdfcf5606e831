#include "tasks/peg_ring/input_map.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tasks::peg_ring {

InputMap inputMapFromName(const std::string& name) {
  if (name == "raw") return InputMap::Raw;
  if (name == "tool_frame") return InputMap::ToolFrame;
  if (name == "contact_polar") return InputMap::ContactPolar;
  throw std::invalid_argument("unknown input map '" + name + "'");
}

const char* inputMapName(InputMap map) {
  switch (map) {
    case InputMap::Raw: return "raw";
    case InputMap::ToolFrame: return "tool_frame";
    case InputMap::ContactPolar: return "contact_polar";
  }
  return "?";
}

int inputDimension(InputMap map) { return map == InputMap::ContactPolar ? 5 : 6; }

Wrench toolFrameWrench(const Wrench& sensor_wrench, const Eigen::Vector3d& tip_in_sensor_m) {
  Wrench w = sensor_wrench;
  const Eigen::Vector3d f = sensor_wrench.head<3>();
  w.tail<3>() = sensor_wrench.tail<3>() - tip_in_sensor_m.cross(f);
  return w;
}

Eigen::Vector2d centreOfPressure(const Wrench& tip_wrench) {
  const double fz = tip_wrench(2);
  if (!(std::abs(fz) >= kMinNormalForceN)) return Eigen::Vector2d::Zero();
  return Eigen::Vector2d(-tip_wrench(4), tip_wrench(3)) / fz;
}

Eigen::VectorXd mapInputs(const Wrench& sensor_wrench, InputMap map, const std::string& input_scaling,
                          const Eigen::Vector3d& tip_in_sensor_m) {
  switch (map) {
    case InputMap::Raw:
      if (input_scaling == "raw") return sensor_wrench;
      return sensor_wrench / std::max(1.0, sensor_wrench.head<3>().norm());
    case InputMap::ToolFrame: {
      const Wrench tip = toolFrameWrench(sensor_wrench, tip_in_sensor_m);
      Eigen::VectorXd x(6);
      x << tip.head<3>() / kInputForceScaleN, tip.tail<3>() / (kInputForceScaleN * kInputLeverScaleM);
      return x;
    }
    case InputMap::ContactPolar: {
      const Eigen::Vector2d c = centreOfPressure(toolFrameWrench(sensor_wrench, tip_in_sensor_m));
      const double n = c.norm();
      Eigen::VectorXd x = Eigen::VectorXd::Zero(5);
      if (!(n > 0) || !std::isfinite(n)) return x;
      const Eigen::Vector2d u = c / n;
      const double m = (n - kLeverCentreM) / kLeverScaleM;
      x << u.x(), u.y(), m, m * u.x(), m * u.y();
      return x;
    }
  }
  throw std::logic_error("unknown input map");
}

}  // namespace tasks::peg_ring
