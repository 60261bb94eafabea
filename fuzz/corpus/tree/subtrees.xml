<root main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <ReactiveFallback>
      <SubTree ID="Avoid"/>
      <Sequence><Repeat arg0="3"><Attraction arg0="2.500"/></Repeat><SubTree ID="Avoid"/></Sequence>
    </ReactiveFallback>
  </BehaviorTree>
  <BehaviorTree ID="Avoid">
    <Action ID="Mulav" arg0="{vvote}" arg1="[1.200;3.400]" arg2="-5.000" arg3="{vprox}"/>
  </BehaviorTree>
</root>
