<!-- The best genome of generation 100 of GP seed 10 of the first deliver benchmark (runs/quality-deliver, issue 9):
     it lifts and carries loads towards the nest but never lowers one there. See bench/gp_escape.sh. -->
<root main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <ReactiveSequence>
        <ReactiveFallback>
          <ReactiveSequence>
            <Porter arg0="12.625"/>
            <ReactiveSequence>
              <Home/>
            </ReactiveSequence>
            <ReactiveFallback>
              <Porter arg0="-9.750"/>
              <ReactiveSequence>
                <Porter arg0="14.750"/>
                <Stop/>
              </ReactiveSequence>
            </ReactiveFallback>
          </ReactiveSequence>
          <Item arg0="-5.000"/>
          <Position/>
        </ReactiveFallback>
        <ReactiveFallback>
          <ReactiveFallback>
            <FixedProbability arg0="6.250"/>
          </ReactiveFallback>
        </ReactiveFallback>
        <ReactiveFallback>
          <ReactiveSequence>
            <Porter arg0="-9.750"/>
            <Stop/>
          </ReactiveSequence>
          <ReactiveFallback>
            <ReactiveFallback>
              <Movcs arg0="{pvote}" arg1="40"/>
            </ReactiveFallback>
          </ReactiveFallback>
        </ReactiveFallback>
        <Porter arg0="-0.500"/>
      </ReactiveSequence>
      <ReactiveFallback>
        <NeighbourCount arg0="14.625" arg1="12.000"/>
        <Home/>
      </ReactiveFallback>
      <Porter arg0="12.625"/>
    </ReactiveFallback>
  </BehaviorTree>
</root>
