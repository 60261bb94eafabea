<BehaviorTree ID="MainTree">
  <ReactiveFallback>
    <ReactiveSequence>
      <Ifsect arg0="{vprox}" arg1="0" arg2="127"/>
      <Mulav arg0="{vscr}" arg1="{vzero}" arg2="-1.000" arg3="{vprox}"/>
      <Movpv arg0="{vvote}" arg1="{vscr}" arg2="64"/>
    </ReactiveSequence>
    <Movcv arg0="{vvote}" arg1="0"/>
  </ReactiveFallback>
</BehaviorTree>
