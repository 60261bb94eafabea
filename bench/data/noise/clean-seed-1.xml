<!-- swarmbt evolve: the best controller so far: generation 214, individual 2, mean fitness 0.812833 (normalised 0.812833) over 2 evaluations, 28 nodes without the frame; on the 16 validation runs: fitness 0.816035 (normalised 0.816035), 3.000 loads delivered per run -->
<root main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <Avoidance/>
      <ReactiveFallback>
        <ReactiveSequence>
          <ReactiveFallback>
            <LiftingPoint arg0="14.500"/>
            <ReactiveSequence>
              <Item arg0="11.000"/>
              <FixedProbability arg0="1.000"/>
              <Exploration/>
            </ReactiveSequence>
            <Porter arg0="-14.375"/>
            <Item arg0="-4.125"/>
          </ReactiveFallback>
          <Movcs arg0="{pvote}" arg1="64"/>
          <ReactiveFallback>
            <ReactiveSequence>
              <LiftingPoint arg0="1.500"/>
              <Movcs arg0="{pvote}" arg1="-105"/>
            </ReactiveSequence>
            <ReactiveSequence>
              <Home/>
              <Position/>
            </ReactiveSequence>
          </ReactiveFallback>
        </ReactiveSequence>
        <ReactiveSequence>
          <FixedProbability arg0="1.000"/>
          <ReactiveSequence>
            <ReactiveFallback>
              <Porter arg0="4.250"/>
              <ReactiveSequence>
                <Nest arg0="-1.000"/>
                <Movcs arg0="{pvote}" arg1="-90"/>
              </ReactiveSequence>
            </ReactiveFallback>
            <Home/>
          </ReactiveSequence>
        </ReactiveSequence>
        <Position/>
      </ReactiveFallback>
    </ReactiveFallback>
  </BehaviorTree>
</root>
