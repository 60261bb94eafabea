<?xml version="1.0" encoding="UTF-8"?>
<!--
  swarmbt behaviour library: the constituent behaviours and conditions of the thesis (§7.2.3,
  SPEC §6), as fixed subtrees in compact syntax. In a controller each is one element, e.g.
  <Attraction arg0="2.500"/>; expanding it gives its body with the arguments substituted.

  On each <BehaviorTree>:
    kind         Action or Condition (how Groot shows it)
    argN         "TYPE: description", TYPE one of the codes of SPEC §3.1 (i8 angle8 fx53 f32 f5 n100)
    gp           "never" (not a GP primitive: Avoidance) or "optional" (off unless configured)
  In a body, an attribute value "$argN" is replaced by the behaviour's argument N.
  A user's own behaviour file has the same form; every command loads it with its library option.
-->
<root BTCPP_format="4">
  <BehaviorTree ID="Exploration" kind="Action" description="Random walk: straight on, and a random new direction away from an obstacle ahead">
    <ReactiveFallback>
      <ReactiveSequence>
        <Ifsect arg0="{vprox}" arg1="0" arg2="127"/>
        <Mulav arg0="{vscr}" arg1="{vzero}" arg2="-1.000" arg3="{vprox}"/>
        <Movpv arg0="{vvote}" arg1="{vscr}" arg2="64"/>
      </ReactiveSequence>
      <Movcv arg0="{vvote}" arg1="0"/>
    </ReactiveFallback>
  </BehaviorTree>
  <BehaviorTree ID="Stop" kind="Action" description="Vote for no motion">
    <Mulav arg0="{vvote}" arg1="{vzero}" arg2="0.000" arg3="{vzero}"/>
  </BehaviorTree>
  <BehaviorTree ID="Attraction" kind="Action" arg0="f5: attraction (a &gt; 0) or repulsion (a &lt; 0) strength" description="Move towards (a &gt; 0) or away from (a &lt; 0) neighbours, avoiding obstacles; straight on with no neighbour">
    <ReactiveSequence>
      <ReactiveFallback>
        <ReactiveSequence>
          <Ifprob arg0="{sn}" arg1="15.000" arg2="0.500"/>
          <Mulav arg0="{vscr}" arg1="{vzero}" arg2="$arg0" arg3="{vattr}"/>
        </ReactiveSequence>
        <Movcv arg0="{vscr}" arg1="0"/>
      </ReactiveFallback>
      <Mulav arg0="{vvote}" arg1="{vscr}" arg2="-5.000" arg3="{vprox}"/>
    </ReactiveSequence>
  </BehaviorTree>
  <BehaviorTree ID="Recruitment" kind="Action" arg0="f5: recruitment (a &gt; 0) or anti-recruitment (a &lt; 0) strength" description="Move towards (a &gt; 0) or away from (a &lt; 0) robots waiting under a lifting point, avoiding obstacles">
    <ReactiveSequence>
      <ReactiveFallback>
        <ReactiveSequence>
          <Ifprob arg0="{sr}" arg1="15.000" arg2="0.500"/>
          <Mulav arg0="{vscr}" arg1="{vzero}" arg2="$arg0" arg3="{vrecr}"/>
        </ReactiveSequence>
        <Movcv arg0="{vscr}" arg1="0"/>
      </ReactiveFallback>
      <Mulav arg0="{vvote}" arg1="{vscr}" arg2="-5.000" arg3="{vprox}"/>
    </ReactiveSequence>
  </BehaviorTree>
  <BehaviorTree ID="Position" kind="Action" description="Move towards the nearest lifting point, avoiding obstacles">
    <Mulav arg0="{vvote}" arg1="{vlift}" arg2="-5.000" arg3="{vprox}"/>
  </BehaviorTree>
  <BehaviorTree ID="Home" kind="Action" description="Move towards the nest, avoiding obstacles">
    <Mulav arg0="{vvote}" arg1="{vhome}" arg2="-5.000" arg3="{vprox}"/>
  </BehaviorTree>
  <BehaviorTree ID="NeighbourCount" kind="Condition" arg0="fx53: steepness k (k &lt; 0: inverted)" arg1="fx53: centre l" description="SUCCESS with probability 1/(1+exp(k*(l-sn)))">
    <Ifprob arg0="{sn}" arg1="$arg0" arg2="$arg1"/>
  </BehaviorTree>
  <BehaviorTree ID="RecruiterCount" kind="Condition" arg0="fx53: steepness k (k &lt; 0: inverted)" arg1="fx53: centre l" description="SUCCESS with probability 1/(1+exp(k*(l-sr)))">
    <Ifprob arg0="{sr}" arg1="$arg0" arg2="$arg1"/>
  </BehaviorTree>
  <BehaviorTree ID="FixedProbability" kind="Condition" arg0="fx53: b, giving the probability 1/(1+exp(-b/4))" description="SUCCESS with a fixed probability">
    <Ifprob arg0="{szero}" arg1="-0.250" arg2="$arg0"/>
  </BehaviorTree>
  <BehaviorTree ID="Porter" kind="Condition" arg0="fx53: b of FixedProbability" description="If another porter of the same load is near (sp &gt; 0) and the robot is not at a lifting point, SUCCESS with a fixed probability">
    <ReactiveSequence>
      <Inverter>
        <Ifsect arg0="{vlift}" arg1="0" arg2="0"/>
      </Inverter>
      <Ifprob arg0="{sp}" arg1="15.000" arg2="0.500"/>
      <FixedProbability arg0="$arg0"/>
    </ReactiveSequence>
  </BehaviorTree>
  <BehaviorTree ID="Nest" kind="Condition" arg0="fx53: b of FixedProbability" description="If the robot is at the nest (|vhome| &lt; 0.1), SUCCESS with a fixed probability">
    <ReactiveSequence>
      <Ifsect arg0="{vhome}" arg1="0" arg2="0"/>
      <FixedProbability arg0="$arg0"/>
    </ReactiveSequence>
  </BehaviorTree>
  <BehaviorTree ID="LiftingPoint" kind="Condition" arg0="fx53: b of FixedProbability" description="If the robot is at a lifting point (|vlift| &lt; 0.1), SUCCESS with a fixed probability">
    <ReactiveSequence>
      <Ifsect arg0="{vlift}" arg1="0" arg2="0"/>
      <FixedProbability arg0="$arg0"/>
    </ReactiveSequence>
  </BehaviorTree>
  <BehaviorTree ID="Item" kind="Condition" arg0="fx53: b of FixedProbability" description="If a load is seen (|vlift| &lt; 1), SUCCESS with a fixed probability">
    <ReactiveSequence>
      <Mulav arg0="{vscr}" arg1="{vzero}" arg2="0.100" arg3="{vlift}"/>
      <Ifsect arg0="{vscr}" arg1="0" arg2="0"/>
      <FixedProbability arg0="$arg0"/>
    </ReactiveSequence>
  </BehaviorTree>
  <BehaviorTree ID="Avoidance" kind="Action" gp="never" description="With an obstacle close ahead (|vprox| &gt; 0.2), vote away from it and succeed; otherwise fail">
    <ReactiveSequence>
      <Mulav arg0="{vscr}" arg1="{vzero}" arg2="0.500" arg3="{vprox}"/>
      <Ifsect arg0="{vscr}" arg1="0" arg2="127"/>
      <Mulav arg0="{vvote}" arg1="{vzero}" arg2="-5.000" arg3="{vprox}"/>
    </ReactiveSequence>
  </BehaviorTree>
  <BehaviorTree ID="Pick" kind="Action" gp="optional" description="At a lifting point vote to lift, otherwise move towards the lifting point">
    <ReactiveFallback>
      <ReactiveSequence>
        <Ifsect arg0="{vlift}" arg1="0" arg2="0"/>
        <Movcs arg0="{pvote}" arg1="127"/>
      </ReactiveSequence>
      <Mulav arg0="{vvote}" arg1="{vlift}" arg2="-5.000" arg3="{vprox}"/>
    </ReactiveFallback>
  </BehaviorTree>
  <BehaviorTree ID="Place" kind="Action" gp="optional" description="At the nest vote to lower, otherwise move towards the nest">
    <ReactiveFallback>
      <ReactiveSequence>
        <Ifsect arg0="{vhome}" arg1="0" arg2="0"/>
        <Movcs arg0="{pvote}" arg1="-128"/>
      </ReactiveSequence>
      <Mulav arg0="{vvote}" arg1="{vhome}" arg2="-5.000" arg3="{vprox}"/>
    </ReactiveFallback>
  </BehaviorTree>
</root>
