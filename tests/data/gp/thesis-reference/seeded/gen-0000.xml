<?xml version="1.0" encoding="UTF-8"?>
<!-- swarmbt evolve: the genomes of one generation (the evolved part, without the frame), with their mean fitness over the generation's evaluation seeds; adjusted = fitness - parsimony_c * size -->
<population generation="0" parsimony_c="-0.6167" seeds="15101103381701200695">
  <individual index="0" origin="seed" fitness="2.017334" normalised="0.557482" adjusted="11.267839" size="15" depth="4">
    <ReactiveFallback>
      <ReactiveSequence>
        <Porter arg0="15.875"/>
        <ReactiveFallback>
          <ReactiveSequence>
            <Nest arg0="15.875"/>
            <Movcs arg0="{pvote}" arg1="-128"/>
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
  </individual>
  <individual index="1" origin="variant" fitness="2.789790" normalised="0.643310" adjusted="8.340093" size="9" depth="2">
    <ReactiveFallback>
      <Item arg0="-13.250"/>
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
  </individual>
  <individual index="2" origin="variant" fitness="-3.000000" normalised="0.000000" adjusted="6.250505" size="15" depth="4">
    <ReactiveFallback>
      <ReactiveSequence>
        <Porter arg0="15.875"/>
        <ReactiveFallback>
          <ReactiveSequence>
            <Nest arg0="15.875"/>
            <Movcs arg0="{pvote}" arg1="-128"/>
          </ReactiveSequence>
          <Home/>
        </ReactiveFallback>
      </ReactiveSequence>
      <ReactiveSequence>
        <LiftingPoint arg0="15.875"/>
        <Movcs arg0="{pvote}" arg1="127"/>
      </ReactiveSequence>
      <ReactiveFallback>
        <Item arg0="15.875"/>
        <Position/>
      </ReactiveFallback>
      <Exploration/>
    </ReactiveFallback>
  </individual>
  <individual index="3" origin="variant" fitness="-1.047863" normalised="0.216904" adjusted="8.819343" size="16" depth="4">
    <ReactiveFallback>
      <ReactiveSequence>
        <Porter arg0="15.875"/>
        <ReactiveFallback>
          <ReactiveSequence>
            <Nest arg0="15.875"/>
            <Movcs arg0="{pvote}" arg1="-128"/>
          </ReactiveSequence>
          <Home/>
        </ReactiveFallback>
      </ReactiveSequence>
      <ReactiveSequence>
        <LiftingPoint arg0="15.875"/>
        <Movcs arg0="{pvote}" arg1="127"/>
      </ReactiveSequence>
      <ReactiveSequence>
        <ForceSuccess>
          <Exploration/>
        </ForceSuccess>
        <Position/>
      </ReactiveSequence>
      <Exploration/>
    </ReactiveFallback>
  </individual>
  <individual index="4" origin="variant" fitness="-0.713333" normalised="0.254074" adjusted="8.537172" size="15" depth="4">
    <ReactiveFallback>
      <ReactiveSequence>
        <Porter arg0="15.875"/>
        <ReactiveFallback>
          <ReactiveSequence>
            <Nest arg0="15.875"/>
            <Movcs arg0="{pvote}" arg1="-128"/>
          </ReactiveSequence>
          <Home/>
        </ReactiveFallback>
      </ReactiveSequence>
      <ReactiveSequence>
        <LiftingPoint arg0="15.875"/>
        <Movcs arg0="{sscr}" arg1="-52"/>
      </ReactiveSequence>
      <ReactiveSequence>
        <Item arg0="15.875"/>
        <Position/>
      </ReactiveSequence>
      <Exploration/>
    </ReactiveFallback>
  </individual>
  <individual index="5" origin="variant" fitness="-3.000000" normalised="0.000000" adjusted="6.250505" size="15" depth="4">
    <ReactiveFallback>
      <ReactiveSequence>
        <Porter arg0="15.875"/>
        <ReactiveFallback>
          <ReactiveSequence>
            <Nest arg0="15.875"/>
            <Movcs arg0="{pvote}" arg1="-128"/>
          </ReactiveSequence>
          <Home/>
        </ReactiveFallback>
      </ReactiveSequence>
      <ReactiveSequence>
        <Stop/>
        <Movcs arg0="{pvote}" arg1="127"/>
      </ReactiveSequence>
      <ReactiveSequence>
        <Item arg0="15.875"/>
        <Position/>
      </ReactiveSequence>
      <Exploration/>
    </ReactiveFallback>
  </individual>
</population>
