<?xml version="1.0" encoding="UTF-8"?>
<!-- A controller in canonical compact form: swarmbt fmt leaves it unchanged. -->
<root main_tree_to_execute="Controller"   project="transport demo" BTCPP_format="4">
<!-- the frame of SPEC §6: avoidance first -->
<BehaviorTree ID="Controller"><ReactiveFallback><Avoidance/>
      <Sequence name="find and lift"><SubTree ID="Search" _autoremap="true"/>
  <Repeati num_cycles="3"><Position></Position></Repeati>
        <Movcs arg1="+127" arg0=" {pvote} "/>
      </Sequence></ReactiveFallback></BehaviorTree>
  <BehaviorTree ID="Search">
    <ReactiveSequence name="ReactiveSequence">
      <Inverter name="Inverter"><Item arg0="-2.1250"/></Inverter>
      <!-- a hand-written random walk -->
      <Fallback>
        <Ifsect arg2="32" arg1="-64" arg0="{vprox}"/>
        <Rotav arg0="{vscr}" arg1="{vattr}" arg2="-128" arg3=" { vprox } "/>
        <Mulav arg0="{vvote}" arg1="{vscr}" arg2="0.0995" arg3="{vprox}"/>
        <Attraction arg0="2.5"/>
      </Fallback>
    </ReactiveSequence>
  </BehaviorTree>
</root>
