<!-- swarmbt evolve: the best controller so far: generation 0, individual 1, mean fitness 2.789790 (normalised 0.643310) over 1 evaluations, 9 nodes without the frame -->
<root main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <Avoidance/>
      <ReactiveFallback>
        <Item arg0="-13.250"/>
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
