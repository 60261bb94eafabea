<!-- swarmbt evolve: the best controller so far: generation 147, individual 27, mean fitness 0.844556 (normalised 0.844556) over 2 evaluations, 21 nodes without the frame; on the 16 validation runs: fitness 0.803396 (normalised 0.803396), 3.000 loads delivered per run -->
<root main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <Avoidance/>
      <ReactiveFallback>
        <ReactiveSequence>
          <Porter arg0="-2.750"/>
          <Home/>
        </ReactiveSequence>
        <ReactiveSequence>
          <ReactiveFallback>
            <ReactiveSequence>
              <Nest arg0="-5.625"/>
              <Movcs arg0="{pvote}" arg1="-84"/>
            </ReactiveSequence>
            <ReactiveFallback>
              <ReactiveSequence>
                <LiftingPoint arg0="13.750"/>
                <Movcs arg0="{pvote}" arg1="14"/>
              </ReactiveSequence>
              <ReactiveSequence>
                <Position/>
                <LiftingPoint arg0="-5.625"/>
              </ReactiveSequence>
              <LiftingPoint arg0="13.750"/>
            </ReactiveFallback>
          </ReactiveFallback>
          <Item arg0="-2.375"/>
        </ReactiveSequence>
        <ReactiveFallback>
          <Porter arg0="-1.250"/>
          <Attraction arg0="2.057"/>
        </ReactiveFallback>
      </ReactiveFallback>
    </ReactiveFallback>
  </BehaviorTree>
</root>
