<?xml version="1.0" encoding="UTF-8"?>
<!-- A controller in canonical compact form: swarmbt fmt leaves it unchanged. -->
<root BTCPP_format="4" main_tree_to_execute="Controller" project="transport demo">
  <!-- the frame of SPEC §6: avoidance first -->
  <BehaviorTree ID="Controller">
    <Control ID="ReactiveFallback" name="ReactiveFallback">
      <Action ID="Avoidance" name="Avoidance"/>
      <Control ID="Sequence" name="find and lift">
        <SubTree ID="Search" _autoremap="true"/>
        <Decorator ID="Repeati" name="Repeati" arg0="3">
          <Action ID="Position"/>
        </Decorator>
        <Action ID="Movcs" name="Movcs" arg0="{pvote}" arg1="127"/>
      </Control>
    </Control>
  </BehaviorTree>
  <BehaviorTree ID="Search">
    <Control ID="ReactiveSequence">
      <Decorator ID="Inverter">
        <Condition ID="Item" arg0="-2.125"/>
      </Decorator>
      <!-- a hand-written random walk -->
      <Control ID="Fallback">
        <Condition ID="Ifsect" arg0="{vprox}" arg1="-64" arg2="32"/>
        <Action ID="Rotav" arg0="{vscr}" arg1="{vattr}" arg2="-128" arg3="{vprox}"/>
        <Action ID="Mulav" arg0="{vvote}" arg1="{vscr}" arg2="0.0995" arg3="{vprox}"/>
        <Action ID="Attraction" arg0="2.500"/>
      </Control>
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <Action ID="Movcs">
      <output_port name="arg0" type="double"/>
      <input_port name="arg1" type="int"/>
    </Action>
  </TreeNodesModel>
</root>
