<!-- The best genome of generation 100 of GP seed 8 of the first deliver benchmark (runs/quality-deliver, issue 9):
     it lifts and carries loads towards the nest but never lowers one there. See bench/gp_escape.sh. -->
<root main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveSequence>
      <ReactiveFallback>
        <ReactiveSequence>
          <ReactiveSequence>
            <FixedProbability arg0="15.125"/>
            <Inverter>
              <Position/>
            </Inverter>
            <ReactiveSequence>
              <ReactiveSequence>
                <Movcs arg0="{pvote}" arg1="96"/>
              </ReactiveSequence>
              <Position/>
              <FixedProbability arg0="-15.375"/>
            </ReactiveSequence>
          </ReactiveSequence>
          <ReactiveFallback>
            <ReactiveSequence>
              <Position/>
              <Movcs arg0="{pvote}" arg1="-97"/>
            </ReactiveSequence>
            <Position/>
            <ReactiveSequence>
              <FixedProbability arg0="15.125"/>
              <Inverter>
                <Position/>
              </Inverter>
              <Position/>
            </ReactiveSequence>
          </ReactiveFallback>
        </ReactiveSequence>
        <LiftingPoint arg0="-14.250"/>
        <ReactiveFallback>
          <ReactiveSequence>
            <Porter arg0="1.625"/>
            <Position/>
          </ReactiveSequence>
          <Movcs arg0="{pvote}" arg1="95"/>
        </ReactiveFallback>
      </ReactiveFallback>
    </ReactiveSequence>
  </BehaviorTree>
</root>
