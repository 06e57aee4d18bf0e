<root BTCPP_format="4" main_tree_to_execute="Top">
  <include path="left.xml"/>
  <include path="right.xml"/>
  <BehaviorTree ID="Top"><Sequence><SubTree ID="Left"/><SubTree ID="Right"/></Sequence></BehaviorTree>
</root>
