<!-- swarmbt evolve: the best controller so far: generation 193, individual 8, mean fitness 0.820556 (normalised 0.820556) over 2 evaluations, 27 nodes without the frame; on the 16 validation runs: fitness 0.782510 (normalised 0.782510), 2.875 loads delivered per run -->
<root main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <Avoidance/>
      <ReactiveFallback>
        <Nest arg0="-4.625"/>
        <ReactiveFallback>
          <ReactiveSequence>
            <Nest arg0="2.500"/>
            <Movcs arg0="{pvote}" arg1="-40"/>
          </ReactiveSequence>
          <ReactiveSequence>
            <ReactiveSequence>
              <LiftingPoint arg0="8.500"/>
              <Movcs arg0="{pvote}" arg1="52"/>
            </ReactiveSequence>
            <ReactiveSequence>
              <LiftingPoint arg0="-13.000"/>
              <Home/>
            </ReactiveSequence>
          </ReactiveSequence>
        </ReactiveFallback>
        <Porter arg0="-13.375"/>
        <ReactiveFallback>
          <ReactiveSequence>
            <Item arg0="-7.250"/>
            <ReactiveFallback>
              <ReactiveSequence>
                <Porter arg0="12.625"/>
                <Position/>
              </ReactiveSequence>
              <Movcs arg0="{pvote}" arg1="85"/>
            </ReactiveFallback>
          </ReactiveSequence>
          <Nest arg0="-13.375"/>
          <ReactiveSequence>
            <Porter arg0="8.500"/>
            <Home/>
          </ReactiveSequence>
          <Position/>
        </ReactiveFallback>
      </ReactiveFallback>
    </ReactiveFallback>
  </BehaviorTree>
</root>
