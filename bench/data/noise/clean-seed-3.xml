<!-- swarmbt evolve: the best controller so far: generation 186, individual 28, mean fitness 0.775000 (normalised 0.775000) over 2 evaluations, 28 nodes without the frame; on the 16 validation runs: fitness 0.812280 (normalised 0.812280), 2.812 loads delivered per run -->
<root main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <Avoidance/>
      <ReactiveFallback>
        <ReactiveFallback>
          <Item arg0="-11.500"/>
          <ReactiveSequence>
            <Nest arg0="-2.250"/>
            <Exploration/>
          </ReactiveSequence>
          <ReactiveFallback>
            <ReactiveSequence>
              <Nest arg0="3.875"/>
              <Position/>
            </ReactiveSequence>
            <ReactiveSequence>
              <Nest arg0="5.000"/>
              <Movcs arg0="{pvote}" arg1="-84"/>
              <Home/>
            </ReactiveSequence>
            <ReactiveSequence>
              <ReactiveFallback>
                <ReactiveSequence>
                  <LiftingPoint arg0="3.625"/>
                  <Movcs arg0="{pvote}" arg1="70"/>
                </ReactiveSequence>
                <ReactiveSequence>
                  <Item arg0="2.625"/>
                  <Exploration/>
                </ReactiveSequence>
                <ReactiveSequence>
                  <Nest arg0="0.375"/>
                  <Exploration/>
                </ReactiveSequence>
                <Porter arg0="11.875"/>
              </ReactiveFallback>
              <Home/>
            </ReactiveSequence>
          </ReactiveFallback>
        </ReactiveFallback>
        <Position/>
      </ReactiveFallback>
    </ReactiveFallback>
  </BehaviorTree>
</root>
