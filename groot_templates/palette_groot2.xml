<?xml version="1.0" encoding="UTF-8"?>
<!-- swarmbt node palette for Groot 2: every custom node of the node library and every behaviour of the behaviour library.
     The thesis' Repeat(n) decorator is Repeati (arg0 = n). Groot also lists BehaviorTree.CPP's
     built-in Repeat (port num_cycles), a different node in BehaviorTree.CPP: use Repeati.
     Generated from the node manifest by the build target groot_templates: do not edit. -->
<root BTCPP_format="4">
  <TreeNodesModel>
    <Decorator ID="Repeati">
      <input_port name="arg0" type="int">arg0: n, number of child successes (n100)</input_port>
      <MetadataFields>
        <Metadata description="The thesis' Repeat(n) decorator (BehaviorTree.CPP's built-in Repeat, with num_cycles, is another node): RUNNING until the child has succeeded n times (Algorithm 8)"/>
      </MetadataFields>
    </Decorator>
    <Action ID="Movcs">
      <output_port name="arg0" type="double">arg0: d, scalar entry written (S!)</output_port>
      <input_port name="arg1" type="int">arg1: i, constant (i8)</input_port>
      <MetadataFields>
        <Metadata description="d &lt;- i"/>
      </MetadataFields>
    </Action>
    <Action ID="Movcv">
      <output_port name="arg0" type="Vector">arg0: d, vector entry written (V!)</output_port>
      <input_port name="arg1" type="int">arg1: i, direction pi*i/128 (angle8)</input_port>
      <MetadataFields>
        <Metadata description="d &lt;- (1, pi*i/128)"/>
      </MetadataFields>
    </Action>
    <Action ID="Movpv">
      <output_port name="arg0" type="Vector">arg0: d, vector entry written (V!)</output_port>
      <input_port name="arg1" type="Vector">arg1: s1, vector entry read (V)</input_port>
      <input_port name="arg2" type="int">arg2: i, half-width pi*|i|/128 of the sector (angle8)</input_port>
      <MetadataFields>
        <Metadata description="d &lt;- unit vector at a random angle within the sector around s1"/>
      </MetadataFields>
    </Action>
    <Action ID="Mulas">
      <output_port name="arg0" type="double">arg0: d, scalar entry written (S!)</output_port>
      <input_port name="arg1" type="double">arg1: s1, scalar entry read (S)</input_port>
      <input_port name="arg2" type="double">arg2: f, real factor (f32)</input_port>
      <input_port name="arg3" type="double">arg3: s2, scalar entry read (S)</input_port>
      <MetadataFields>
        <Metadata description="d &lt;- s1 + f*s2"/>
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
    <Action ID="Rotav">
      <output_port name="arg0" type="Vector">arg0: d, vector entry written (V!)</output_port>
      <input_port name="arg1" type="Vector">arg1: s1, vector entry read (V)</input_port>
      <input_port name="arg2" type="int">arg2: i, rotation pi*i/128 (angle8)</input_port>
      <input_port name="arg3" type="Vector">arg3: s2, vector entry read (V)</input_port>
      <MetadataFields>
        <Metadata description="d &lt;- s1 + R(s2, pi*i/128)"/>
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
    <Action ID="Exploration">
      <MetadataFields>
        <Metadata description="Random walk: straight on, and a random new direction away from an obstacle ahead"/>
      </MetadataFields>
    </Action>
    <Action ID="Stop">
      <MetadataFields>
        <Metadata description="Vote for no motion"/>
      </MetadataFields>
    </Action>
    <Action ID="Attraction">
      <input_port name="arg0" type="double">arg0: attraction (a &gt; 0) or repulsion (a &lt; 0) strength (f5)</input_port>
      <MetadataFields>
        <Metadata description="Move towards (a &gt; 0) or away from (a &lt; 0) neighbours, avoiding obstacles; straight on with no neighbour"/>
      </MetadataFields>
    </Action>
    <Action ID="Recruitment">
      <input_port name="arg0" type="double">arg0: recruitment (a &gt; 0) or anti-recruitment (a &lt; 0) strength (f5)</input_port>
      <MetadataFields>
        <Metadata description="Move towards (a &gt; 0) or away from (a &lt; 0) robots waiting under a lifting point, avoiding obstacles"/>
      </MetadataFields>
    </Action>
    <Action ID="Position">
      <MetadataFields>
        <Metadata description="Move towards the nearest lifting point, avoiding obstacles"/>
      </MetadataFields>
    </Action>
    <Action ID="Home">
      <MetadataFields>
        <Metadata description="Move towards the nest, avoiding obstacles"/>
      </MetadataFields>
    </Action>
    <Condition ID="NeighbourCount">
      <input_port name="arg0" type="double">arg0: steepness k (k &lt; 0: inverted) (fx53)</input_port>
      <input_port name="arg1" type="double">arg1: centre l (fx53)</input_port>
      <MetadataFields>
        <Metadata description="SUCCESS with probability 1/(1+exp(k*(l-sn)))"/>
      </MetadataFields>
    </Condition>
    <Condition ID="RecruiterCount">
      <input_port name="arg0" type="double">arg0: steepness k (k &lt; 0: inverted) (fx53)</input_port>
      <input_port name="arg1" type="double">arg1: centre l (fx53)</input_port>
      <MetadataFields>
        <Metadata description="SUCCESS with probability 1/(1+exp(k*(l-sr)))"/>
      </MetadataFields>
    </Condition>
    <Condition ID="FixedProbability">
      <input_port name="arg0" type="double">arg0: b, giving the probability 1/(1+exp(-b/4)) (fx53)</input_port>
      <MetadataFields>
        <Metadata description="SUCCESS with a fixed probability"/>
      </MetadataFields>
    </Condition>
    <Condition ID="Porter">
      <input_port name="arg0" type="double">arg0: b of FixedProbability (fx53)</input_port>
      <MetadataFields>
        <Metadata description="If another porter of the same load is near (sp &gt; 0) and the robot is not at a lifting point, SUCCESS with a fixed probability"/>
      </MetadataFields>
    </Condition>
    <Condition ID="Nest">
      <input_port name="arg0" type="double">arg0: b of FixedProbability (fx53)</input_port>
      <MetadataFields>
        <Metadata description="If the robot is at the nest (|vhome| &lt; 0.1), SUCCESS with a fixed probability"/>
      </MetadataFields>
    </Condition>
    <Condition ID="LiftingPoint">
      <input_port name="arg0" type="double">arg0: b of FixedProbability (fx53)</input_port>
      <MetadataFields>
        <Metadata description="If the robot is at a lifting point (|vlift| &lt; 0.1), SUCCESS with a fixed probability"/>
      </MetadataFields>
    </Condition>
    <Condition ID="Item">
      <input_port name="arg0" type="double">arg0: b of FixedProbability (fx53)</input_port>
      <MetadataFields>
        <Metadata description="If a load is seen (|vlift| &lt; 1), SUCCESS with a fixed probability"/>
      </MetadataFields>
    </Condition>
    <Action ID="Avoidance">
      <MetadataFields>
        <Metadata description="With an obstacle close ahead (|vprox| &gt; 0.2), vote away from it and succeed; otherwise fail"/>
      </MetadataFields>
    </Action>
    <Action ID="Pick">
      <MetadataFields>
        <Metadata description="At a lifting point vote to lift, otherwise move towards the lifting point"/>
      </MetadataFields>
    </Action>
    <Action ID="Place">
      <MetadataFields>
        <Metadata description="At the nest vote to lower, otherwise move towards the nest"/>
      </MetadataFields>
    </Action>
  </TreeNodesModel>
</root>
