<!-- swarmbt evolve: the best controller so far: generation 202, individual 17, mean fitness 0.775111 (normalised 0.775111) over 2 evaluations, 30 nodes without the frame; on the 16 validation runs: fitness 0.807083 (normalised 0.807083), 3.000 loads delivered per run -->
<root main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <Avoidance/>
      <ReactiveFallback>
        <ReactiveSequence>
          <LiftingPoint arg0="2.750"/>
          <Movcs arg0="{pvote}" arg1="22"/>
        </ReactiveSequence>
        <ReactiveFallback>
          <ReactiveSequence>
            <Porter arg0="-1.625"/>
            <Home/>
            <ReactiveSequence>
              <Porter arg0="7.500"/>
              <Movcs arg0="{pvote}" arg1="117"/>
            </ReactiveSequence>
            <ReactiveFallback>
              <LiftingPoint arg0="6.750"/>
              <Attraction arg0="1.864"/>
            </ReactiveFallback>
          </ReactiveSequence>
          <ReactiveSequence>
            <Nest arg0="-3.625"/>
            <Movcs arg0="{pvote}" arg1="-28"/>
          </ReactiveSequence>
          <ReactiveSequence>
            <Nest arg0="-14.500"/>
            <ReactiveSequence>
              <LiftingPoint arg0="13.375"/>
              <Movcs arg0="{pvote}" arg1="46"/>
              <ReactiveSequence>
                <NeighbourCount arg0="-7.625" arg1="8.000"/>
                <Attraction arg0="-1.539"/>
              </ReactiveSequence>
            </ReactiveSequence>
            <LiftingPoint arg0="0.250"/>
            <ReactiveFallback>
              <LiftingPoint arg0="13.375"/>
              <Movcs arg0="{pvote}" arg1="46"/>
            </ReactiveFallback>
          </ReactiveSequence>
          <Position/>
        </ReactiveFallback>
      </ReactiveFallback>
    </ReactiveFallback>
  </BehaviorTree>
</root>
