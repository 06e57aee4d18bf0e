<root main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <SequenceStar>
      <SubTreePlus ID="Other" __shared_blackboard="true"/>
      <RetryUntilSuccesful num_attempts="1"><AlwaysSuccess/></RetryUntilSuccesful>
    </SequenceStar>
  </BehaviorTree>
  <BehaviorTree ID="Other"><Parallel success_threshold="1" failure_threshold="1"><AlwaysSuccess/></Parallel></BehaviorTree>
</root>
