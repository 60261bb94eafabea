<!-- swarmbt evolve: the best controller so far: generation 1, individual 0, mean fitness -2.998750 (normalised 0.000139) over 2 evaluations, 1 node without the frame -->
<root main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <Avoidance/>
      <Attraction arg0="3.150"/>
    </ReactiveFallback>
  </BehaviorTree>
</root>
