#pragma once
// The leaves of the peg-ring tree (paper Fig. 9; experiments/trees/peg_ring.xml):
//
//   Sequence
//   ├── Fallback                       be above the insertion point
//   │   ├── AtApproachPose      (C)
//   │   └── MoveToApproach      (A)    transfer skill (DMP arc) to approach height above the target
//   ├── Parallel success_count=1       insert while watching the force
//   │   ├── Insert              (A)    descend skill, guarded: the set point freezes at |f| > h1
//   │   └── WatchForce          (A)    contact seen: settle, average the wrench, conclude the attempt
//   ├── Fallback                       inserted, or predict and try again
//   │   ├── InsertionSucceeded  (C)    |f − f_d| < h2
//   │   └── PredictAndRealign   (A)    policy -> next point; retract skill; Failure (the attempt failed)
//   ├── LocateCentre            (A)    not in Fig. 9: with policy.relabel located_centre, guarded moves
//   │                                  against the hole's wall locate its centre for the labels; else a no-op
//   └── PlaceAndRetract         (A)    retract skill out of the ring
//
// A failed attempt makes the root fail; the runner ticks it again from the root, which moves to the new
// point: one root cycle is one attempt. Nodes act through the PegRingContext given at registration.
#include "bt/factory.hpp"
#include "tasks/peg_ring/context.hpp"

namespace tasks::peg_ring {

/// Registers the eight leaves acting on `context` (a constructor argument of every node; it must outlive
/// the trees built). With `context` null the nodes can be built (to validate a tree file) but throw
/// bt::LogicError when ticked.
void registerPegRingNodes(bt::Factory& factory, PegRingContext* context);

}  // namespace tasks::peg_ring
