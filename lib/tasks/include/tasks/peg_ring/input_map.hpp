#pragma once
// The input maps of the learned peg-ring policies (`policy.inputs`): what the BLS sees of a contact wrench.
// One map feeds the calibration fit, every prediction and every update. Each is a pure function of the
// wrench and of what the robot knows from its tool description (the tip's position in the sensor frame);
// none reads the ring's position.
//
//   raw           the paper's six components, as measured in the sensor frame, with `policy.input_scaling`
//                 ("per_newton": divided by max(1 N, |F|); "raw": as measured); the BLS z-scores them on the
//                 calibration probes (bls.standardize_inputs, the paper's setting). 6 inputs.
//   tool_frame    the wrench moved from the sensor to the peg's tip, as F/T drivers do with the tool transform
//                 (F_tip = F, τ_tip = τ − r × F, r = the tip in the sensor frame), on fixed physical scales:
//                 F / f_s and τ_tip / (f_s ℓ_s), f_s = kInputForceScaleN, ℓ_s = kInputLeverScaleM. 6 inputs.
//   contact_polar from the tip wrench: the centre of pressure in the tip plane, c = (−τ_y, τ_x) / f_z (the lever
//                 of f_z about the tip, i.e. τ/f_z turned by 90° in the table plane); its unit direction
//                 u = c/|c|, its size m = (|c| − kLeverCentreM) / kLeverScaleM, and their product m·u.
//                 5 inputs (u_x, u_y, m, m u_x, m u_y). Below kMinNormalForceN of f_z, or with |c| = 0, all 0.
// The scales are physical constants, not fitted: a z-score fitted on a few calibration probes (whose lever
// sizes are nearly equal) amplifies noise in the size; the BLS's own z-score is off for these two maps.
#include <Eigen/Core>
#include <string>

#include "tasks/peg_ring/types.hpp"

namespace tasks::peg_ring {

enum class InputMap { Raw, ToolFrame, ContactPolar };

/// "raw" | "tool_frame" | "contact_polar" (throws std::invalid_argument for another name).
InputMap inputMapFromName(const std::string& name);
const char* inputMapName(InputMap map);
/// Number of inputs the map produces (6, 6, 5).
int inputDimension(InputMap map);

constexpr double kInputForceScaleN = 6.0;    ///< the descent's press force (motion.press_force_n of the experiments)
constexpr double kInputLeverScaleM = 0.019;  ///< the peg's radius: torques of a rim contact are ~ f_s · ℓ_s
constexpr double kLeverCentreM = 0.016;      ///< the rim contact's lever at the task's offsets is about 16 mm
constexpr double kLeverScaleM = 0.002;       ///< it moves by about 2 mm over the 1–5 mm offsets
constexpr double kMinNormalForceN = 0.5;     ///< below this f_z there is no contact to take a lever from

/// The wrench about the tip: F unchanged, τ − r × F (r: tip position in the sensor frame, m).
Wrench toolFrameWrench(const Wrench& sensor_wrench, const Eigen::Vector3d& tip_in_sensor_m);

/// The centre of pressure in the tip plane, (−τ_y, τ_x)/f_z of a tip wrench; zero below kMinNormalForceN.
Eigen::Vector2d centreOfPressure(const Wrench& tip_wrench);

/// The map's input vector for one sensor-frame wrench.
Eigen::VectorXd mapInputs(const Wrench& sensor_wrench, InputMap map, const std::string& input_scaling,
                          const Eigen::Vector3d& tip_in_sensor_m);

}  // namespace tasks::peg_ring
