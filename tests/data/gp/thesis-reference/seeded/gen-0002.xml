<?xml version="1.0" encoding="UTF-8"?>
<!-- swarmbt evolve: the genomes of one generation (the evolved part, without the frame), with their mean fitness over the generation's evaluation seeds; adjusted = fitness - parsimony_c * size -->
<population generation="2" parsimony_c="-0.213162" seeds="14283582032697662456">
  <individual index="0" origin="elite" fitness="1.036871" normalised="0.448541" adjusted="4.234304" size="15" depth="4">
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
  <individual index="1" origin="elite" fitness="-1.058333" normalised="0.215741" adjusted="2.139099" size="15" depth="4">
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
  <individual index="2" origin="elite" fitness="-0.906790" normalised="0.232579" adjusted="2.930130" size="18" depth="4">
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
  <individual index="3" origin="crossover" fitness="-1.258333" normalised="0.193519" adjusted="3.218073" size="21" depth="5">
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
        <Movcs arg0="{sscr}" arg1="-52"/>
      </ReactiveSequence>
      <ReactiveSequence>
        <Item arg0="15.875"/>
        <Position/>
      </ReactiveSequence>
      <Exploration/>
    </ReactiveFallback>
  </individual>
  <individual index="4" origin="crossover" fitness="-2.461667" normalised="0.059815" adjusted="1.588415" size="19" depth="4">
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
        <Porter arg0="15.875"/>
        <ReactiveFallback>
          <ReactiveSequence>
            <Nest arg0="15.875"/>
            <Movcs arg0="{pvote}" arg1="-128"/>
          </ReactiveSequence>
          <Home/>
        </ReactiveFallback>
      </ReactiveSequence>
      <Exploration/>
    </ReactiveFallback>
  </individual>
  <individual index="5" origin="crossover" fitness="-0.906790" normalised="0.232579" adjusted="2.077481" size="14" depth="4">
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
      <ForceSuccess>
        <Exploration/>
      </ForceSuccess>
      <Exploration/>
    </ReactiveFallback>
  </individual>
</population>
