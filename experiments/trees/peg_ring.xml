<?xml version="1.0" encoding="UTF-8"?>
<!-- Peg-ring assembly, the paper's Fig. 9: one Sequence, two Fallbacks, one Parallel, two Conditions,
     five Actions, and LocateCentre (a no-op unless policy.relabel is located_centre: then guarded moves
     against the hole's wall locate its centre after a success, for the labels). Ticked from the root at the experiment's bt_rate_hz; a failed attempt fails the root and
     the next tick starts the next attempt at the point the policy predicted. Leaves: lib/tasks/peg_ring/nodes.hpp -->
<root BTCPP_format="4" main_tree_to_execute="PegRing">
  <BehaviorTree ID="PegRing">
    <Sequence name="assemble">
      <Fallback name="above_target">
        <AtApproachPose name="at_approach_pose"/>
        <MoveToApproach name="move_to_approach"/>
      </Fallback>
      <Parallel name="insert_and_watch" success_count="1" failure_count="1">
        <Insert name="insert"/>
        <WatchForce name="watch_force"/>
      </Parallel>
      <Fallback name="inserted_or_realign">
        <InsertionSucceeded name="insertion_succeeded"/>
        <PredictAndRealign name="predict_and_realign"/>
      </Fallback>
      <LocateCentre name="locate_centre"/>
      <PlaceAndRetract name="place_and_retract"/>
    </Sequence>
  </BehaviorTree>
</root>
