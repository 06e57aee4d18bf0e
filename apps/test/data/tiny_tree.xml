<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <AlwaysSuccess/>
      <Wait wait_duration="1.0"/>
    </Sequence>
  </BehaviorTree>
</root>
