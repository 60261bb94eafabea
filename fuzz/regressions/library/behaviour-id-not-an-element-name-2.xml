<root>
  <BehaviorTree ID="Wander" kind="Action" arg0="angle8: spread" description="move on with a random turn">
    <Movpv arg0="{vvote}" arg1="{vzero}" arg2="$arg0"/>
  </BehaviorTree>
  <BehaviorTree ID="Cr<![CDATA[owd" kind="Condition" arg0="fx53: slope" arg1="fx53: offset" gp="optional">
    <ReactiveSequence>
      <NeighbourCount arg0="$arg0" arg1="$arg1"/>
      <Inverter><Ifsect arg0="{vprox}" arg1="0" arg2="127"/></Inverter>
    </ReactiveSequence>
  </BehaviorTree>
</root>
