<?xml version="1.0"?>
<!-- Tabletop wiping (paper §III.A). Strokes repeat until every part lies in the end zone. Inside a
     stroke, OnTrack guards Wipe reactively: a hand dragging the pad off its track halts the stroke
     (its phase is kept), ReturnToTrack (skill 2) brings the pad back, the retry starts Wipe again
     and it resumes where it stopped. Skill 1 = TransferToStroke, skill 2 = ReturnToTrack and
     LeaveTable, skill 3 = Wipe. -->
<root BTCPP_format="4" main_tree_to_execute="Wiping">
  <BehaviorTree ID="Wiping">
    <RetryUntilSuccessful name="UntilClean" num_attempts="40">
      <Fallback name="CleanOrStroke">
        <TableClean/>
        <ForceFailure>
          <Sequence name="OneStroke">
            <PlanStroke start="{stroke_start}" end="{stroke_end}"/>
            <TransferToStroke goal="{stroke_start}"/>
            <RetryUntilSuccessful name="UntilStrokeDone" num_attempts="20">
              <Fallback name="WipeOrRecover">
                <ReactiveSequence name="WipeOnTrack">
                  <OnTrack/>
                  <Wipe start="{stroke_start}" end="{stroke_end}"/>
                </ReactiveSequence>
                <ForceFailure>
                  <ReturnToTrack/>
                </ForceFailure>
              </Fallback>
            </RetryUntilSuccessful>
            <LeaveTable/>
          </Sequence>
        </ForceFailure>
      </Fallback>
    </RetryUntilSuccessful>
  </BehaviorTree>
</root>
