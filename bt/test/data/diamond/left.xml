<root BTCPP_format="4">
  <include path="common.xml"/>
  <BehaviorTree ID="Left"><SubTree ID="Common"/></BehaviorTree>
</root>
