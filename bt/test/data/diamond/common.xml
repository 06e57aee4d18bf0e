<root BTCPP_format="4">
  <BehaviorTree ID="Common"><AlwaysSuccess/></BehaviorTree>
</root>
