<root>
  <BehaviorTree ID="Wander on" kind="Action">
    <Movcv arg0="{vvote}" arg1="0"/>
  </BehaviorTree>
</root>
