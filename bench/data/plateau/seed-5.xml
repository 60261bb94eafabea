<!-- The best genome of generation 100 of GP seed 5 of the first deliver benchmark (runs/quality-deliver, issue 9):
     it lifts and carries loads towards the nest but never lowers one there. See bench/gp_escape.sh. -->
<root main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Inverter>
      <ReactiveSequence>
        <ReactiveFallback>
          <ReactiveSequence>
            <Item arg0="-2.875"/>
            <Movcs arg0="{pvote}" arg1="16"/>
          </ReactiveSequence>
          <ReactiveSequence>
            <ReactiveFallback>
              <ReactiveSequence>
                <Item arg0="-5.375"/>
                <Exploration/>
              </ReactiveSequence>
              <Porter arg0="7.000"/>
            </ReactiveFallback>
            <ReactiveFallback>
              <Home/>
            </ReactiveFallback>
            <Home/>
          </ReactiveSequence>
          <ReactiveSequence>
            <Position/>
            <ReactiveFallback>
              <Attraction arg0="-1.811"/>
              <ReactiveSequence>
                <Item arg0="-2.875"/>
              </ReactiveSequence>
            </ReactiveFallback>
          </ReactiveSequence>
          <ReactiveSequence>
            <Item arg0="-5.375"/>
            <ReactiveFallback>
              <Home/>
            </ReactiveFallback>
          </ReactiveSequence>
        </ReactiveFallback>
        <LiftingPoint arg0="11.875"/>
        <ReactiveSequence>
          <Item arg0="-2.875"/>
          <NeighbourCount arg0="-4.250" arg1="-2.875"/>
        </ReactiveSequence>
      </ReactiveSequence>
    </Inverter>
  </BehaviorTree>
</root>
