<!-- Evolved by: swarmbt evolve --config tests/data/gp/tiny.xml --seed-tree examples/gp/seed.xml --out DIR --generations 12 --threads 1 (a short run on the one-load tiny scenario; DIR/best.xml) -->
<!-- swarmbt evolve: the best controller so far: generation 3, individual 6, mean fitness -0.777083 (normalised 0.074306) over 2 evaluations, 19 nodes without the frame -->
<root main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <Avoidance/>
      <ReactiveFallback>
        <ReactiveSequence>
          <Porter arg0="4.625"/>
          <ReactiveFallback>
            <ReactiveSequence>
              <Porter arg0="15.875"/>
              <Sequence>
                <ReactiveSequence>
                  <LiftingPoint arg0="15.875"/>
                  <Movcs arg0="{pvote}" arg1="-70"/>
                </ReactiveSequence>
                <Home/>
              </Sequence>
            </ReactiveSequence>
            <Home/>
          </ReactiveFallback>
        </ReactiveSequence>
        <ReactiveSequence>
          <LiftingPoint arg0="15.875"/>
          <Movcs arg0="{pvote}" arg1="127"/>
        </ReactiveSequence>
        <ReactiveSequence>
          <Item arg0="15.875"/>
          <Position/>
        </ReactiveSequence>
        <Exploration/>
      </ReactiveFallback>
    </ReactiveFallback>
  </BehaviorTree>
</root>
