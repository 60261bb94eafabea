<?xml version="1.0" encoding="UTF-8"?>
<root main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback name="top">
      <Avoidance/>
      <ReactiveSequence>
        <Porter arg0="1.000"/>
        <Repeat arg0="3">
          <Mulav arg0="{vvote}" arg1="{vlift}" arg2="-5.000" arg3="{vprox}"/>
        </Repeat>
      </ReactiveSequence>
      <SubTree ID="Search" name="search"/>
    </ReactiveFallback>
  </BehaviorTree>
  <BehaviorTree ID="Search">
    <Sequence>
      <Ifsect arg0="{vattr}" arg1="0" arg2="64"/>
      <Attraction name="towards &amp; with" arg0="2.500"/>
      <Attraction arg0="-1.250"/>
      <Inverter>
        <NeighbourCount arg0="-1.500" arg1="2.000"/>
      </Inverter>
      <Attraction arg0="2.500"/>
      <AlwaysSuccess/>
    </Sequence>
  </BehaviorTree>
</root>
