<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by swarmbt groot for Groot 2 (behaviours: leaf; source BTCPP_format: none). Convert back with: swarmbt compact FILE -->
<!-- A sample controller for the Groot tests -->
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback name="top">
      <Avoidance/>
      <!-- lift when a porter -->
      <ReactiveSequence>
        <Porter arg0="1.000"/>
        <Repeati arg0="3">
          <Mulav arg0="{vvote}" arg1="{vlift}" arg2="-5.000" arg3="{vprox}"/>
        </Repeati>
      </ReactiveSequence>
      <SubTree ID="Search" name="search" _autoremap="true"/>
    </ReactiveFallback>
  </BehaviorTree>
  <!-- the search for a load -->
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
  <TreeNodesModel>
    <Decorator ID="Repeati">
      <input_port name="arg0" type="int">arg0: n, number of child successes (n100)</input_port>
      <MetadataFields>
        <Metadata description="The thesis' Repeat(n) decorator (BehaviorTree.CPP's built-in Repeat, with num_cycles, is another node): RUNNING until the child has succeeded n times (Algorithm 8)"/>
      </MetadataFields>
    </Decorator>
    <Action ID="Mulav">
      <output_port name="arg0" type="Vector">arg0: d, vector entry written (V!)</output_port>
      <input_port name="arg1" type="Vector">arg1: s1, vector entry read (V)</input_port>
      <input_port name="arg2" type="double">arg2: f, real factor (f32)</input_port>
      <input_port name="arg3" type="Vector">arg3: s2, vector entry read (V)</input_port>
      <MetadataFields>
        <Metadata description="d &lt;- s1 + f*s2 (vectors)"/>
      </MetadataFields>
    </Action>
    <Condition ID="Ifsect">
      <input_port name="arg0" type="Vector">arg0: s1, vector entry read (V)</input_port>
      <input_port name="arg1" type="int">arg1: i, sector centre pi*i/128 (angle8)</input_port>
      <input_port name="arg2" type="int">arg2: j, sector half-width pi*|j|/256 (i8)</input_port>
      <MetadataFields>
        <Metadata description="SUCCESS if s1 lies in the sector (j = 0: if |s1| &lt; 0.1)"/>
      </MetadataFields>
    </Condition>
    <Action ID="Attraction">
      <input_port name="arg0" type="double">arg0: attraction (a &gt; 0) or repulsion (a &lt; 0) strength (f5)</input_port>
      <MetadataFields>
        <Metadata description="Move towards (a &gt; 0) or away from (a &lt; 0) neighbours, avoiding obstacles; straight on with no neighbour"/>
      </MetadataFields>
    </Action>
    <Condition ID="NeighbourCount">
      <input_port name="arg0" type="double">arg0: steepness k (k &lt; 0: inverted) (fx53)</input_port>
      <input_port name="arg1" type="double">arg1: centre l (fx53)</input_port>
      <MetadataFields>
        <Metadata description="SUCCESS with probability 1/(1+exp(k*(l-sn)))"/>
      </MetadataFields>
    </Condition>
    <Condition ID="Porter">
      <input_port name="arg0" type="double">arg0: b of FixedProbability (fx53)</input_port>
      <MetadataFields>
        <Metadata description="If another porter of the same load is near (sp &gt; 0) and the robot is not at a lifting point, SUCCESS with a fixed probability"/>
      </MetadataFields>
    </Condition>
    <Action ID="Avoidance">
      <MetadataFields>
        <Metadata description="With an obstacle close ahead (|vprox| &gt; 0.2), vote away from it and succeed; otherwise fail"/>
      </MetadataFields>
    </Action>
    <SubTree ID="Search"/>
  </TreeNodesModel>
</root>
