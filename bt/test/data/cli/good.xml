<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence name="root">
      <Spin spin_dist="1.57"/>
      <Wait wait_duration="1.0"/>
    </Sequence>
  </BehaviorTree>
</root>
