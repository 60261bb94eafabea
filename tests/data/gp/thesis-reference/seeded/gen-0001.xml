<?xml version="1.0" encoding="UTF-8"?>
<!-- swarmbt evolve: the genomes of one generation (the evolved part, without the frame), with their mean fitness over the generation's evaluation seeds; adjusted = fitness - parsimony_c * size -->
<population generation="1" parsimony_c="-0.203454" seeds="589713481883821209">
  <individual index="0" origin="elite" fitness="2.155754" normalised="0.572862" adjusted="5.207561" size="15" depth="4">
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
  <individual index="1" origin="elite" fitness="-2.734583" normalised="0.029491" adjusted="0.520678" size="16" depth="4">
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
  <individual index="2" origin="elite" fitness="-1.050000" normalised="0.216667" adjusted="2.001808" size="15" depth="4">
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
  <individual index="3" origin="crossover" fitness="-3.000000" normalised="0.000000" adjusted="-0.355100" size="13" depth="3">
    <ReactiveFallback>
      <ReactiveFallback>
        <ReactiveSequence>
          <Nest arg0="15.875"/>
          <Movcs arg0="{pvote}" arg1="-128"/>
        </ReactiveSequence>
        <Home/>
      </ReactiveFallback>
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
  <individual index="4" origin="crossover" fitness="-2.980000" normalised="0.002222" adjusted="0.275261" size="16" depth="4">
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
        <Ifsect arg0="{vprox}" arg1="-94" arg2="-2"/>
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
  <individual index="5" origin="crossover" fitness="-2.734583" normalised="0.029491" adjusted="0.927586" size="18" depth="4">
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
      <ReactiveFallback>
        <Item arg0="15.875"/>
        <Position/>
      </ReactiveFallback>
    </ReactiveFallback>
  </individual>
</population>
