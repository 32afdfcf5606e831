#pragma once
// The behavior-tree leaf nodes of the wiping task (experiments/trees/wiping.xml):
//
//   TableClean        Condition  every perceived part lies in the end zone
//   PlanStroke        Action     picks the lane with the most perceived dirty parts; outputs start, end (x;y)
//   TransferToStroke  Action     skill 1: arc to the stroke start at hover height (input goal)
//   OnTrack           Condition  pad within recovery.deviation_threshold_m of the stroke's reference
//   Wipe              Action     skill 3: force-controlled stroke (inputs start, end); halted = paused,
//                                started again = resumed at its phase
//   ReturnToTrack     Action     skill 2: back above the paused stroke's reference point (a landing point
//                                free of perceived parts)
//   LeaveTable        Action     skill 2: lift the pad off the table to hover height
//
// The nodes act on the WipingContext given at registration (a constructor argument of every node).
#include <string>

#include "bt/factory.hpp"
#include "tasks/wiping/wiping_controller.hpp"

namespace tasks::wiping {

/// What the nodes may use: the robot's own controller and the perceived part positions (the camera's
/// latest detections, kept current by the runner). No path to the simulator's truth.
struct WipingContext {
  WipingController* controller = nullptr;
  const std::vector<Eigen::Vector3d>* perceived_parts_m = nullptr;
  CleaningSpec cleaning;
};

/// Registers the seven leaves acting on `context`, which must outlive the trees built. With `context`
/// null the nodes can be built (to validate or render a tree file) but throw bt::LogicError when ticked.
void registerWipingNodes(bt::Factory& factory, WipingContext* context);

}  // namespace tasks::wiping
