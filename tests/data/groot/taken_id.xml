<root main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <Exploration/>
      <SubTree ID="Exploration"/>
      <Attraction arg0="1.000"/>
      <SubTree ID="Attraction"/>
    </ReactiveFallback>
  </BehaviorTree>
  <BehaviorTree ID="Exploration">
    <Movcv arg0="{vvote}" arg1="64"/>
  </BehaviorTree>
  <BehaviorTree ID="Attraction">
    <Attraction arg0="-1.000"/>
  </BehaviorTree>
</root>
