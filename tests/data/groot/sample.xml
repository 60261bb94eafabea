<?xml version="1.0" encoding="UTF-8"?>
<!-- A sample controller for the Groot tests -->
<root main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback name="top">
      <Avoidance/>
      <!-- lift when a porter -->
      <ReactiveSequence>
        <Porter arg0="1.000"/>
        <Repeat arg0="3">
          <Mulav arg0="{vvote}" arg1="{vlift}" arg2="-5" arg3="{vprox}"/>
        </Repeat>
      </ReactiveSequence>
      <SubTree ID="Search" name="search"/>
    </ReactiveFallback>
  </BehaviorTree>
  <!-- the search for a load -->
  <BehaviorTree ID="Search">
    <Sequence>
      <Ifsect arg0="{vattr}" arg1="0" arg2="64"/>
      <Attraction name="towards &amp; with" arg0="2.5"/>
      <Attraction arg0="-1.25"/>
      <Inverter>
        <NeighbourCount arg0="-1.500" arg1="2.000"/>
      </Inverter>
      <Attraction arg0="2.500"/>
      <AlwaysSuccess/>
    </Sequence>
  </BehaviorTree>
</root>
