<!-- The best genome of generation 90 of GP seed 9 of the first deliver benchmark (runs/quality-deliver, issue 9):
     it lifts and carries loads towards the nest but never lowers one there. See bench/gp_escape.sh. -->
<root main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <ReactiveFallback>
        <ReactiveFallback>
          <ReactiveSequence>
            <FixedProbability arg0="-4.625"/>
            <Exploration/>
          </ReactiveSequence>
          <ReactiveSequence>
            <ReactiveFallback>
              <ReactiveSequence>
                <LiftingPoint arg0="-8.250"/>
                <Stop/>
                <LiftingPoint arg0="5.250"/>
                <LiftingPoint arg0="-8.375"/>
              </ReactiveSequence>
              <LiftingPoint arg0="-8.250"/>
            </ReactiveFallback>
            <Movcs arg0="{pvote}" arg1="5"/>
            <ReactiveSequence>
              <NeighbourCount arg0="2.875" arg1="7.125"/>
            </ReactiveSequence>
            <ReactiveFallback>
              <Home/>
              <ReactiveSequence>
                <Porter arg0="-2.000"/>
              </ReactiveSequence>
            </ReactiveFallback>
          </ReactiveSequence>
          <ReactiveSequence>
            <Porter arg0="-2.000"/>
            <Home/>
          </ReactiveSequence>
        </ReactiveFallback>
        <Porter arg0="-14.000"/>
        <Position/>
      </ReactiveFallback>
    </ReactiveFallback>
  </BehaviorTree>
</root>
