<?xml version="1.0" encoding="UTF-8"?>
<!-- A controller in canonical compact form: swarmbt fmt leaves it unchanged. -->
<root BTCPP_format="4" main_tree_to_execute="Controller" project="transport demo">
  <!-- the frame of SPEC §6: avoidance first -->
  <BehaviorTree ID="Controller">
    <ReactiveFallback>
      <Avoidance/>
      <Sequence name="find and lift">
        <SubTree ID="Search"/>
        <Repeat arg0="3">
          <Position/>
        </Repeat>
        <Movcs arg0="{pvote}" arg1="127"/>
      </Sequence>
    </ReactiveFallback>
  </BehaviorTree>
  <BehaviorTree ID="Search">
    <ReactiveSequence>
      <Inverter>
        <Item arg0="-2.125"/>
      </Inverter>
      <!-- a hand-written random walk -->
      <Fallback>
        <Ifsect arg0="{vprox}" arg1="-64" arg2="32"/>
        <Rotav arg0="{vscr}" arg1="{vattr}" arg2="-128" arg3="{vprox}"/>
        <Mulav arg0="{vvote}" arg1="{vscr}" arg2="0.0995" arg3="{vprox}"/>
        <Attraction arg0="2.500"/>
      </Fallback>
    </ReactiveSequence>
  </BehaviorTree>
</root>
