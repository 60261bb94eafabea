<?xml version="1.0" encoding="UTF-8"?>
<!--
  A hand-written collective-transport controller, the seed tree of the README's demo evolution
  (the command is in README.md).

  It is a framed controller (ReactiveFallback(Avoidance, evolved), SPEC §6), so `check` and
  `simulate` take it as it is; `evolve` recognises the frame and evolves what is inside it.
  A porter (in a group, not at a lifting point: it carries) heads home and votes to lower at
  the nest; a robot at a lifting point votes to lift; one that sees a load goes to its nearest
  lifting point; the others explore.
-->
<root main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <Avoidance/>
      <ReactiveFallback>
        <ReactiveSequence>
          <Porter arg0="15.875"/>
          <ReactiveFallback>
            <ReactiveSequence>
              <Nest arg0="15.875"/>
              <Movcs arg0="{pvote}" arg1="-128"/>
            </ReactiveSequence>
            <Home/>
          </ReactiveFallback>
        </ReactiveSequence>
        <ReactiveSequence>
          <LiftingPoint arg0="15.875"/>
          <Movcs arg0="{pvote}" arg1="127"/>
        </ReactiveSequence>
        <ReactiveSequence>
          <Item arg0="15.875"/>
          <Position/>
        </ReactiveSequence>
        <Exploration/>
      </ReactiveFallback>
    </ReactiveFallback>
  </BehaviorTree>
</root>
