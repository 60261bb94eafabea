<!-- swarmbt evolve: the best controller so far: generation 169, individual 29, mean fitness 0.807444 (normalised 0.807444) over 2 evaluations, 29 nodes without the frame; on the 16 validation runs: fitness 0.781431 (normalised 0.781431), 2.938 loads delivered per run -->
<root main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <Avoidance/>
      <ReactiveFallback>
        <ReactiveSequence>
          <Nest arg0="-15.375"/>
          <ReactiveFallback>
            <Porter arg0="-2.500"/>
            <Movcs arg0="{pvote}" arg1="-58"/>
          </ReactiveFallback>
          <Porter arg0="0.125"/>
        </ReactiveSequence>
        <ReactiveSequence>
          <ReactiveFallback>
            <Porter arg0="0.125"/>
            <ReactiveSequence>
              <ReactiveSequence>
                <Item arg0="-1.750"/>
                <Exploration/>
              </ReactiveSequence>
              <ReactiveSequence>
                <ReactiveFallback>
                  <FixedProbability arg0="0.875"/>
                  <Porter arg0="-5.625"/>
                </ReactiveFallback>
                <Movcs arg0="{pvote}" arg1="-23"/>
              </ReactiveSequence>
              <Home/>
            </ReactiveSequence>
          </ReactiveFallback>
          <Home/>
        </ReactiveSequence>
        <ReactiveSequence>
          <FixedProbability arg0="-10.875"/>
          <ReactiveSequence>
            <ReactiveFallback>
              <FixedProbability arg0="0.875"/>
              <Porter arg0="-9.750"/>
            </ReactiveFallback>
            <Movcs arg0="{pvote}" arg1="42"/>
          </ReactiveSequence>
        </ReactiveSequence>
        <Position/>
      </ReactiveFallback>
    </ReactiveFallback>
  </BehaviorTree>
</root>
