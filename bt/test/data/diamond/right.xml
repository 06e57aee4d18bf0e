<root BTCPP_format="4">
  <include path="common.xml"/>
  <BehaviorTree ID="Right"><SubTree ID="Common"/></BehaviorTree>
</root>
