<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by swarmbt groot for Groot 1 (behaviours: subtree; source BTCPP_format: none). Convert back with: swarmbt compact FILE -->
<!-- A sample controller for the Groot tests -->
<root main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback name="top">
      <SubTreePlus ID="Avoidance" __autoremap="true"/>
      <!-- lift when a porter -->
      <ReactiveSequence>
        <SubTreePlus ID="Porter" arg0="1.000" __autoremap="true"/>
        <Decorator ID="Repeati" arg0="3">
          <Action ID="Mulav" arg0="{vvote}" arg1="{vlift}" arg2="-5.000" arg3="{vprox}"/>
        </Decorator>
      </ReactiveSequence>
      <SubTree ID="Search" name="search" __shared_blackboard="true"/>
    </ReactiveFallback>
  </BehaviorTree>
  <!-- the search for a load -->
  <BehaviorTree ID="Search">
    <Sequence>
      <Condition ID="Ifsect" arg0="{vattr}" arg1="0" arg2="64"/>
      <SubTreePlus ID="Attraction" name="towards &amp; with" arg0="2.500" __autoremap="true"/>
      <SubTreePlus ID="Attraction" arg0="-1.250" __autoremap="true"/>
      <Inverter>
        <SubTreePlus ID="NeighbourCount" arg0="-1.500" arg1="2.000" __autoremap="true"/>
      </Inverter>
      <SubTreePlus ID="Attraction" arg0="2.500" __autoremap="true"/>
      <AlwaysSuccess/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Avoidance">
    <ReactiveSequence>
      <Action ID="Mulav" arg0="{vscr}" arg1="{vzero}" arg2="0.500" arg3="{vprox}"/>
      <Condition ID="Ifsect" arg0="{vscr}" arg1="0" arg2="127"/>
      <Action ID="Mulav" arg0="{vvote}" arg1="{vzero}" arg2="-5.000" arg3="{vprox}"/>
    </ReactiveSequence>
  </BehaviorTree>
  <BehaviorTree ID="Porter">
    <ReactiveSequence>
      <Inverter>
        <Condition ID="Ifsect" arg0="{vlift}" arg1="0" arg2="0"/>
      </Inverter>
      <Condition ID="Ifprob" arg0="{sp}" arg1="15.000" arg2="0.500"/>
      <SubTreePlus ID="FixedProbability" arg0="{arg0}" __autoremap="true"/>
    </ReactiveSequence>
  </BehaviorTree>
  <BehaviorTree ID="Attraction">
    <ReactiveSequence>
      <ReactiveFallback>
        <ReactiveSequence>
          <Condition ID="Ifprob" arg0="{sn}" arg1="15.000" arg2="0.500"/>
          <Action ID="Mulav" arg0="{vscr}" arg1="{vzero}" arg2="{arg0}" arg3="{vattr}"/>
        </ReactiveSequence>
        <Action ID="Movcv" arg0="{vscr}" arg1="0"/>
      </ReactiveFallback>
      <Action ID="Mulav" arg0="{vvote}" arg1="{vscr}" arg2="-5.000" arg3="{vprox}"/>
    </ReactiveSequence>
  </BehaviorTree>
  <BehaviorTree ID="NeighbourCount">
    <Condition ID="Ifprob" arg0="{sn}" arg1="{arg0}" arg2="{arg1}"/>
  </BehaviorTree>
  <BehaviorTree ID="FixedProbability">
    <Condition ID="Ifprob" arg0="{szero}" arg1="-0.250" arg2="{arg0}"/>
  </BehaviorTree>
  <TreeNodesModel>
    <Decorator ID="Repeati">
      <input_port name="arg0" type="int">arg0: n, number of child successes (n100)</input_port>
      <MetadataFields>
        <Metadata description="The thesis' Repeat(n) decorator (BehaviorTree.CPP's built-in Repeat, with num_cycles, is another node): RUNNING until the child has succeeded n times (Algorithm 8)"/>
      </MetadataFields>
    </Decorator>
    <Action ID="Movcv">
      <output_port name="arg0" type="Vector">arg0: d, vector entry written (V!)</output_port>
      <input_port name="arg1" type="int">arg1: i, direction pi*i/128 (angle8)</input_port>
      <MetadataFields>
        <Metadata description="d &lt;- (1, pi*i/128)"/>
      </MetadataFields>
    </Action>
    <Action ID="Mulav">
      <output_port name="arg0" type="Vector">arg0: d, vector entry written (V!)</output_port>
      <input_port name="arg1" type="Vector">arg1: s1, vector entry read (V)</input_port>
      <input_port name="arg2" type="double">arg2: f, real factor (f32)</input_port>
      <input_port name="arg3" type="Vector">arg3: s2, vector entry read (V)</input_port>
      <MetadataFields>
        <Metadata description="d &lt;- s1 + f*s2 (vectors)"/>
      </MetadataFields>
    </Action>
    <Condition ID="Ifprob">
      <input_port name="arg0" type="double">arg0: s1, scalar entry read (S)</input_port>
      <input_port name="arg1" type="double">arg1: k, steepness (fx53)</input_port>
      <input_port name="arg2" type="double">arg2: l, centre (fx53)</input_port>
      <MetadataFields>
        <Metadata description="SUCCESS with probability 1/(1+exp(k*(l-s1)))"/>
      </MetadataFields>
    </Condition>
    <Condition ID="Ifsect">
      <input_port name="arg0" type="Vector">arg0: s1, vector entry read (V)</input_port>
      <input_port name="arg1" type="int">arg1: i, sector centre pi*i/128 (angle8)</input_port>
      <input_port name="arg2" type="int">arg2: j, sector half-width pi*|j|/256 (i8)</input_port>
      <MetadataFields>
        <Metadata description="SUCCESS if s1 lies in the sector (j = 0: if |s1| &lt; 0.1)"/>
      </MetadataFields>
    </Condition>
    <SubTree ID="Avoidance">
      <MetadataFields>
        <Metadata description="With an obstacle close ahead (|vprox| &gt; 0.2), vote away from it and succeed; otherwise fail"/>
      </MetadataFields>
    </SubTree>
    <SubTree ID="Porter">
      <input_port name="arg0" type="double">arg0: b of FixedProbability (fx53)</input_port>
      <MetadataFields>
        <Metadata description="If another porter of the same load is near (sp &gt; 0) and the robot is not at a lifting point, SUCCESS with a fixed probability"/>
      </MetadataFields>
    </SubTree>
    <SubTree ID="Search"/>
    <SubTree ID="Attraction">
      <input_port name="arg0" type="double">arg0: attraction (a &gt; 0) or repulsion (a &lt; 0) strength (f5)</input_port>
      <MetadataFields>
        <Metadata description="Move towards (a &gt; 0) or away from (a &lt; 0) neighbours, avoiding obstacles; straight on with no neighbour"/>
      </MetadataFields>
    </SubTree>
    <SubTree ID="NeighbourCount">
      <input_port name="arg0" type="double">arg0: steepness k (k &lt; 0: inverted) (fx53)</input_port>
      <input_port name="arg1" type="double">arg1: centre l (fx53)</input_port>
      <MetadataFields>
        <Metadata description="SUCCESS with probability 1/(1+exp(k*(l-sn)))"/>
      </MetadataFields>
    </SubTree>
    <SubTree ID="FixedProbability">
      <input_port name="arg0" type="double">arg0: b, giving the probability 1/(1+exp(-b/4)) (fx53)</input_port>
      <MetadataFields>
        <Metadata description="SUCCESS with a fixed probability"/>
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
