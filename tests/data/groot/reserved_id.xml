<root main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <Avoidance/>
      <SubTree ID="Home"/>
    </ReactiveFallback>
  </BehaviorTree>
  <BehaviorTree ID="Home">
    <Mulav arg0="{vvote}" arg1="{vhome}" arg2="-5.000" arg3="{vprox}"/>
  </BehaviorTree>
</root>
