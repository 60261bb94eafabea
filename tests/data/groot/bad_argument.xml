<root main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveSequence name="ReactiveSequence">
      <Action ID="Mulav" arg0="{vvote}" arg1="{vhome}" arg2="{vprox}" arg3="{vprox}" name="Mulav"/>
      <Action ID="Mulavv" arg0="{vvote}"/>
    </ReactiveSequence>
  </BehaviorTree>
</root>
