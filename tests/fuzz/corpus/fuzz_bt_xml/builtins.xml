<root BTCPP_format="4">
  <BehaviorTree>
    <Sequence>
      <Script code="i := 0; x := 0.5; mode := 1; name := 'peg'"/>
      <KeepRunningUntilFailure>
        <AsyncSequence>
          <ScriptCondition code="i &lt; 20 &amp;&amp; name == 'peg'"/>
          <Script code="i += 1; mode = i &amp; 3; x = x * 2 - 1"/>
          <IfThenElse><ScriptCondition code="(i &amp; 1) == 0"/><Sleep msec="20"/><Delay delay_msec="10"><AlwaysSuccess/></Delay></IfThenElse>
          <Switch3 variable="{mode}" case_1="0" case_2="1" case_3="2">
            <AlwaysSuccess _post="x += 1"/><Sleep msec="10" _while="x &gt; -100"/><ForceFailure><AlwaysSuccess/></ForceFailure><AlwaysSuccess/>
          </Switch3>
          <WhileDoElse><ScriptCondition code="x &gt; 1 ? true : false"/><AlwaysSuccess/><AlwaysFailure _onFailure="x := 0"/></WhileDoElse>
          <ParallelAll max_failures="2"><AlwaysSuccess _skipIf="i &gt; 5"/><Sleep msec="10"/><AlwaysFailure/></ParallelAll>
          <TryCatch catch_on_halt="true"><AlwaysSuccess _failureIf="(i &amp; 4) != 0"/><AlwaysSuccess/></TryCatch>
          <RunOnce then_skip="false"><AlwaysSuccess/></RunOnce>
          <LoopDouble queue="1.5;2;3" value="{k}" if_empty="SUCCESS"><Script code="x = x + k"/></LoopDouble>
          <Precondition if="i &gt; 0" else="SKIPPED"><AsyncFallback><AlwaysFailure/><AlwaysSuccess/></AsyncFallback></Precondition>
          <SkipUnlessUpdated entry="i"><AlwaysSuccess/></SkipUnlessUpdated>
          <WaitValueUpdate entry="{i}"><AlwaysSuccess/></WaitValueUpdate>
          <SetBlackboard value="2.5" output_key="y"/><UnsetBlackboard key="y"/><WasEntryUpdated entry="i"/>
          <SequenceStar><AlwaysSuccess/></SequenceStar>
        </AsyncSequence>
      </KeepRunningUntilFailure>
    </Sequence>
  </BehaviorTree>
</root>
