<!-- swarmbt evolve: the best controller so far: generation 134, individual 20, mean fitness 0.819889 (normalised 0.819889) over 2 evaluations, 28 nodes without the frame; on the 16 validation runs: fitness 0.791236 (normalised 0.791236), 3.000 loads delivered per run -->
<root main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <Avoidance/>
      <ReactiveFallback>
        <ReactiveSequence>
          <ReactiveSequence>
            <ReactiveFallback>
              <ReactiveSequence>
                <Porter arg0="5.500"/>
                <Home/>
              </ReactiveSequence>
              <ReactiveSequence>
                <Nest arg0="-7.250"/>
                <Movcs arg0="{pvote}" arg1="-116"/>
              </ReactiveSequence>
            </ReactiveFallback>
            <Movcs arg0="{pvote}" arg1="127"/>
          </ReactiveSequence>
          <ReactiveSequence>
            <ReactiveSequence>
              <ReactiveFallback>
                <Porter arg0="5.500"/>
                <Home/>
              </ReactiveFallback>
              <Item arg0="12.000"/>
            </ReactiveSequence>
            <Movcs arg0="{pvote}" arg1="127"/>
          </ReactiveSequence>
        </ReactiveSequence>
        <ReactiveSequence>
          <ReactiveSequence>
            <Item arg0="-10.000"/>
            <Movcs arg0="{pvote}" arg1="103"/>
          </ReactiveSequence>
          <ReactiveFallback>
            <FixedProbability arg0="-1.250"/>
            <Porter arg0="2.125"/>
            <Porter arg0="8.375"/>
          </ReactiveFallback>
          <Movcs arg0="{pvote}" arg1="22"/>
        </ReactiveSequence>
        <Position/>
      </ReactiveFallback>
    </ReactiveFallback>
  </BehaviorTree>
</root>
