<root BTCPP_format="4">
  <include path="a.xml"/>
  <BehaviorTree ID="B"><AlwaysSuccess/></BehaviorTree>
</root>
