<?xml version="1.0"?>
<root main_tree_to_execute="BehaviorTree">
  <!-- ////////// -->
  <BehaviorTree ID="BehaviorTree">
    <ReactiveFallback>
      <SubTree ID="Avoid"/>
      <Repeat name="twice" arg0="2">
        <Movcv arg0="{vvote}" arg1="64"/>
      </Repeat>
    </ReactiveFallback>
  </BehaviorTree>
  <!-- ////////// -->
  <BehaviorTree ID="Avoid">
    <ReactiveSequence>
      <Ifsect arg0="{vprox}" arg1="0" arg2="127"/>
      <Mulav arg0="{vvote}" arg1="{vzero}" arg2="-5.000" arg3="{vprox}"/>
    </ReactiveSequence>
  </BehaviorTree>
  <!-- ////////// -->
  <!-- ////////// -->
</root>
