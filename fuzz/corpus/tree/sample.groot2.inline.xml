<!-- Written by swarmbt groot for Groot 2 (behaviours: inline; source BTCPP_format: none). Convert back with: swarmbt compact FILE -->
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback name="top">
      <ReactiveSequence>
        <Mulav arg0="{vscr}" arg1="{vzero}" arg2="0.500" arg3="{vprox}"/>
        <Ifsect arg0="{vscr}" arg1="0" arg2="127"/>
        <Mulav arg0="{vvote}" arg1="{vzero}" arg2="-5.000" arg3="{vprox}"/>
      </ReactiveSequence>
      <ReactiveSequence>
        <ReactiveSequence>
          <Inverter>
            <Ifsect arg0="{vlift}" arg1="0" arg2="0"/>
          </Inverter>
          <Ifprob arg0="{sp}" arg1="15.000" arg2="0.500"/>
          <Ifprob arg0="{szero}" arg1="-0.250" arg2="1.000"/>
        </ReactiveSequence>
        <Repeati arg0="3">
          <Mulav arg0="{vvote}" arg1="{vlift}" arg2="-5.000" arg3="{vprox}"/>
        </Repeati>
      </ReactiveSequence>
      <Sequence>
        <Ifsect arg0="{vattr}" arg1="0" arg2="64"/>
        <ReactiveSequence>
          <ReactiveFallback>
            <ReactiveSequence>
              <Ifprob arg0="{sn}" arg1="15.000" arg2="0.500"/>
              <Mulav arg0="{vscr}" arg1="{vzero}" arg2="2.500" arg3="{vattr}"/>
            </ReactiveSequence>
            <Movcv arg0="{vscr}" arg1="0"/>
          </ReactiveFallback>
          <Mulav arg0="{vvote}" arg1="{vscr}" arg2="-5.000" arg3="{vprox}"/>
        </ReactiveSequence>
        <ReactiveSequence>
          <ReactiveFallback>
            <ReactiveSequence>
              <Ifprob arg0="{sn}" arg1="15.000" arg2="0.500"/>
              <Mulav arg0="{vscr}" arg1="{vzero}" arg2="-1.250" arg3="{vattr}"/>
            </ReactiveSequence>
            <Movcv arg0="{vscr}" arg1="0"/>
          </ReactiveFallback>
          <Mulav arg0="{vvote}" arg1="{vscr}" arg2="-5.000" arg3="{vprox}"/>
        </ReactiveSequence>
        <Inverter>
          <Ifprob arg0="{sn}" arg1="-1.500" arg2="2.000"/>
        </Inverter>
        <ReactiveSequence>
          <ReactiveFallback>
            <ReactiveSequence>
              <Ifprob arg0="{sn}" arg1="15.000" arg2="0.500"/>
              <Mulav arg0="{vscr}" arg1="{vzero}" arg2="2.500" arg3="{vattr}"/>
            </ReactiveSequence>
            <Movcv arg0="{vscr}" arg1="0"/>
          </ReactiveFallback>
          <Mulav arg0="{vvote}" arg1="{vscr}" arg2="-5.000" arg3="{vprox}"/>
        </ReactiveSequence>
        <AlwaysSuccess/>
      </Sequence>
    </ReactiveFallback>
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
  </TreeNodesModel>
</root>
