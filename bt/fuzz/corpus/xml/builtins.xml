<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <Script code="x := 1; mode := 'a'"/>
      <SubTree ID="Inner" value="{x}" _autoremap="false"/>
      <Parallel success_count="-1" failure_count="1">
        <Timeout msec="200"><Sleep msec="100"/></Timeout>
        <Delay delay_msec="50"><AlwaysSuccess _skipIf="x == 2"/></Delay>
      </Parallel>
      <Switch2 variable="{mode}" case_1="a" case_2="b">
        <RetryUntilSuccessful num_attempts="2"><ScriptCondition code="x &gt; 0"/></RetryUntilSuccessful>
        <ForceFailure><AlwaysSuccess/></ForceFailure>
        <AlwaysFailure/>
      </Switch2>
      <LoopInt queue="1;2;3" value="{v}"><Precondition if="v != 2" else="SUCCESS"><SaySomething message="{v}"/></Precondition></LoopInt>
      <TryCatch><IfThenElse><CheckBattery/><AlwaysSuccess/></IfThenElse><AlwaysSuccess _onSuccess="x += 1"/></TryCatch>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Inner">
    <ReactiveSequence><WasEntryUpdated entry="value"/><SetBlackboard output_key="out" value="{value}"/></ReactiveSequence>
  </BehaviorTree>
</root>
