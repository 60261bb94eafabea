<!-- swarmbt evolve: the best controller so far: generation 196, individual 13, mean fitness 0.747667 (normalised 0.747667) over 2 evaluations, 29 nodes without the frame; on the 16 validation runs: fitness 0.775085 (normalised 0.775085), 2.938 loads delivered per run -->
<root main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <Avoidance/>
      <ReactiveSequence>
        <ReactiveFallback>
          <ReactiveSequence>
            <ReactiveFallback>
              <ReactiveSequence>
                <Porter arg0="-2.875"/>
                <Home/>
              </ReactiveSequence>
              <ReactiveFallback>
                <ReactiveSequence>
                  <LiftingPoint arg0="-11.375"/>
                  <Movcs arg0="{pvote}" arg1="58"/>
                </ReactiveSequence>
                <FixedProbability arg0="7.125"/>
              </ReactiveFallback>
            </ReactiveFallback>
            <Position/>
            <ReactiveSequence>
              <FixedProbability arg0="6.875"/>
              <FixedProbability arg0="-4.250"/>
            </ReactiveSequence>
          </ReactiveSequence>
          <ReactiveFallback>
            <Porter arg0="13.750"/>
            <Movcs arg0="{pvote}" arg1="11"/>
          </ReactiveFallback>
        </ReactiveFallback>
        <ReactiveFallback>
          <ReactiveSequence>
            <LiftingPoint arg0="3.875"/>
            <Home/>
          </ReactiveSequence>
          <ReactiveSequence>
            <Nest arg0="14.625"/>
            <Movcs arg0="{pvote}" arg1="-47"/>
          </ReactiveSequence>
        </ReactiveFallback>
        <ReactiveSequence>
          <Exploration/>
          <FixedProbability arg0="-4.250"/>
        </ReactiveSequence>
      </ReactiveSequence>
    </ReactiveFallback>
  </BehaviorTree>
</root>
