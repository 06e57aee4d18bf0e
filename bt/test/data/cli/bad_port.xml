<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Sequence>
      <Spin spin_distance="1.57"/>
    </Sequence>
  </BehaviorTree>
</root>
