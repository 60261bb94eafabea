<?xml version="1.0" encoding="UTF-8"?>
<!--
  Reference controller for collective transport, written by hand from the node and behaviour
  library only (docs/simulator.md explains each branch). The branches, in priority order:

  Carrying        in a group (sp > 0) with the platform camera off (|vlift| = 1, never seen
                  while the camera is on and a load is under it): at the nest vote to lower
                  (pvote -128), otherwise Home. A porter at the nest lowers for the group,
                  because the group sums its platform votes.
  AtLiftingPoint  directly under a lifting point (|vlift| < 0.1): once the group has formed
                  (sp > 0) vote to lift (pvote 127), otherwise wait (Stop).
  Blocked         under a load but pressed by another robot (|vprox| >= 0.05): the nearest
                  lifting point is taken; explore for 3 s (Repeat 30 ticks; Sequence keeps its
                  place between ticks) before trying again.
  LoadSeen        the platform camera sees the load (|vlift| < 0.95): Position.
  Exploration     otherwise a random walk.

  It is not framed by Avoidance: Avoidance would push waiting porters off their points
  whenever another robot passes; every motion branch has its own -5 vprox term instead.
  Thesis scenario, seeds 1 to 20 (swarmbt simulate with 20 runs): 2.9 of the 3 loads
  delivered on average, each load in at least 19 of the 20 runs.
-->
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <ReactiveSequence name="Carrying">
        <Ifprob arg0="{sp}" arg1="15.875" arg2="0.500"/>
        <Mulav arg0="{vscr}" arg1="{vzero}" arg2="0.105" arg3="{vlift}"/>
        <Inverter>
          <Ifsect arg0="{vscr}" arg1="0" arg2="0"/>
        </Inverter>
        <ReactiveFallback>
          <ReactiveSequence name="AtNest">
            <Ifsect arg0="{vhome}" arg1="0" arg2="0"/>
            <Movcs arg0="{pvote}" arg1="-128"/>
          </ReactiveSequence>
          <Home/>
        </ReactiveFallback>
      </ReactiveSequence>
      <ReactiveSequence name="AtLiftingPoint">
        <Ifsect arg0="{vlift}" arg1="0" arg2="0"/>
        <ReactiveFallback>
          <ReactiveSequence name="GroupFormed">
            <Ifprob arg0="{sp}" arg1="15.875" arg2="0.500"/>
            <Movcs arg0="{pvote}" arg1="127"/>
          </ReactiveSequence>
          <Stop/>
        </ReactiveFallback>
      </ReactiveSequence>
      <Sequence name="Blocked">
        <Mulav arg0="{vscr}" arg1="{vzero}" arg2="0.105" arg3="{vlift}"/>
        <Ifsect arg0="{vscr}" arg1="0" arg2="0"/>
        <Mulav arg0="{vscr}" arg1="{vzero}" arg2="2.000" arg3="{vprox}"/>
        <Inverter>
          <Ifsect arg0="{vscr}" arg1="0" arg2="0"/>
        </Inverter>
        <Repeat arg0="30">
          <Exploration/>
        </Repeat>
      </Sequence>
      <ReactiveSequence name="LoadSeen">
        <Mulav arg0="{vscr}" arg1="{vzero}" arg2="0.105" arg3="{vlift}"/>
        <Ifsect arg0="{vscr}" arg1="0" arg2="0"/>
        <Position/>
      </ReactiveSequence>
      <Exploration/>
    </ReactiveFallback>
  </BehaviorTree>
</root>
