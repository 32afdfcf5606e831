<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <ReactiveSequence>
      <ScriptCondition code="@count := 0; true"/>
      <SubTree ID="Child" _autoremap="true" _skipIf="false"/>
      <SubTree ID="Other" target="{count}" _onSuccess="@count += 1"/>
    </ReactiveSequence>
  </BehaviorTree>
  <BehaviorTree ID="Child"><LoopInt queue="1;2" value="{v}"><Script code="@count += v"/></LoopInt></BehaviorTree>
  <BehaviorTree ID="Other"><Script code="target *= 2"/></BehaviorTree>
  <TreeNodesModel><Action ID="Script"><input_port name="code"/></Action></TreeNodesModel>
</root>
