<?xml version="1.0" encoding="UTF-8"?>
<!-- swarmbt evolve: the genomes of one generation (the evolved part, without the frame), with their mean fitness over the generation's evaluation seeds; adjusted = fitness - parsimony_c * size -->
<population generation="1" parsimony_c="-9.44965e-06" seeds="16408908856873062306 788209040752097222">
  <individual index="0" origin="elite" fitness="-2.998750" normalised="0.000139" adjusted="-2.998741" size="1" depth="0">
    <Attraction arg0="3.150"/>
  </individual>
  <individual index="1" origin="elite" fitness="-3.000000" normalised="0.000000" adjusted="-2.999546" size="48" depth="5">
    <ForceSuccess>
      <ReactiveSequence>
        <ForceFailure>
          <ForceFailure>
            <Inverter>
              <Mulas arg0="{sscr}" arg1="{sp}" arg2="-21.716" arg3="{pvote}"/>
            </Inverter>
          </ForceFailure>
        </ForceFailure>
        <Inverter>
          <Repeat arg0="96">
            <ReactiveFallback>
              <Nest arg0="4.250"/>
            </ReactiveFallback>
          </Repeat>
        </Inverter>
        <ForceSuccess>
          <ForceFailure>
            <Inverter>
              <AlwaysFailure/>
            </Inverter>
          </ForceFailure>
        </ForceSuccess>
        <ReactiveSequence>
          <Sequence>
            <Fallback>
              <Nest arg0="-2.375"/>
              <Home/>
            </Fallback>
          </Sequence>
          <Fallback>
            <ReactiveSequence>
              <Movcv arg0="{vvote}" arg1="-34"/>
              <NeighbourCount arg0="15.750" arg1="-9.750"/>
              <Ifprob arg0="{szero}" arg1="8.625" arg2="3.125"/>
              <FixedProbability arg0="1.500"/>
            </ReactiveSequence>
            <Fallback>
              <FixedProbability arg0="-6.125"/>
              <FixedProbability arg0="9.250"/>
              <Mulas arg0="{pvote}" arg1="{pvote}" arg2="6.052" arg3="{sscr}"/>
              <Attraction arg0="-0.574"/>
            </Fallback>
            <Fallback>
              <Movcv arg0="{vvote}" arg1="-32"/>
            </Fallback>
            <ReactiveSequence>
              <Nest arg0="11.125"/>
              <Home/>
            </ReactiveSequence>
          </Fallback>
          <Inverter>
            <ReactiveSequence>
              <Rotav arg0="{vvote}" arg1="{vzero}" arg2="-41" arg3="{vattr}"/>
            </ReactiveSequence>
          </Inverter>
          <Fallback>
            <Fallback>
              <Movcs arg0="{sscr}" arg1="26"/>
            </Fallback>
            <Fallback>
              <Attraction arg0="4.405"/>
            </Fallback>
            <Sequence>
              <LiftingPoint arg0="-7.375"/>
              <Mulas arg0="{sscr}" arg1="{szero}" arg2="1.916" arg3="{sp}"/>
              <Movcs arg0="{pvote}" arg1="72"/>
              <AlwaysSuccess/>
            </Sequence>
          </Fallback>
        </ReactiveSequence>
      </ReactiveSequence>
    </ForceSuccess>
  </individual>
  <individual index="2" origin="elite" fitness="-3.000000" normalised="0.000000" adjusted="-2.999887" size="12" depth="4">
    <Inverter>
      <ForceSuccess>
        <ReactiveFallback>
          <ReactiveSequence>
            <Rotav arg0="{vscr}" arg1="{vscr}" arg2="52" arg3="{vprox}"/>
          </ReactiveSequence>
          <Repeat arg0="71">
            <Nest arg0="5.375"/>
          </Repeat>
          <Sequence>
            <Ifsect arg0="{vattr}" arg1="125" arg2="84"/>
            <Stop/>
            <Attraction arg0="0.208"/>
            <Mulav arg0="{vscr}" arg1="{vprox}" arg2="25.803" arg3="{vattr}"/>
          </Sequence>
        </ReactiveFallback>
      </ForceSuccess>
    </Inverter>
  </individual>
  <individual index="3" origin="crossover" fitness="-3.000000" normalised="0.000000" adjusted="-2.999858" size="15" depth="4">
    <Inverter>
      <ForceSuccess>
        <ReactiveFallback>
          <Sequence>
            <Ifsect arg0="{vattr}" arg1="125" arg2="84"/>
            <Stop/>
            <Attraction arg0="0.208"/>
            <Mulav arg0="{vscr}" arg1="{vprox}" arg2="25.803" arg3="{vattr}"/>
          </Sequence>
          <Repeat arg0="71">
            <Nest arg0="5.375"/>
          </Repeat>
          <Sequence>
            <Ifsect arg0="{vattr}" arg1="125" arg2="84"/>
            <Stop/>
            <Attraction arg0="0.208"/>
            <Mulav arg0="{vscr}" arg1="{vprox}" arg2="25.803" arg3="{vattr}"/>
          </Sequence>
        </ReactiveFallback>
      </ForceSuccess>
    </Inverter>
  </individual>
  <individual index="4" origin="crossover" fitness="-2.998750" normalised="0.000139" adjusted="-2.998646" size="11" depth="4">
    <Inverter>
      <ForceSuccess>
        <ReactiveFallback>
          <Attraction arg0="3.150"/>
          <Repeat arg0="71">
            <Nest arg0="5.375"/>
          </Repeat>
          <Sequence>
            <Ifsect arg0="{vattr}" arg1="125" arg2="84"/>
            <Stop/>
            <Attraction arg0="0.208"/>
            <Mulav arg0="{vscr}" arg1="{vprox}" arg2="25.803" arg3="{vattr}"/>
          </Sequence>
        </ReactiveFallback>
      </ForceSuccess>
    </Inverter>
  </individual>
  <individual index="5" origin="crossover" fitness="-3.000000" normalised="0.000000" adjusted="-2.999972" size="3" depth="2">
    <ReactiveSequence>
      <Repeat arg0="51">
        <Mulas arg0="{pvote}" arg1="{szero}" arg2="17.487" arg3="{szero}"/>
      </Repeat>
    </ReactiveSequence>
  </individual>
  <individual index="6" origin="crossover" fitness="-3.000000" normalised="0.000000" adjusted="-2.999991" size="1" depth="0">
    <FixedProbability arg0="1.750"/>
  </individual>
  <individual index="7" origin="crossover" fitness="-3.000000" normalised="0.000000" adjusted="-2.999934" size="7" depth="3">
    <Inverter>
      <Sequence>
        <Home/>
        <LiftingPoint arg0="4.375"/>
        <LiftingPoint arg0="-4.625"/>
        <ForceFailure>
          <Exploration/>
        </ForceFailure>
      </Sequence>
    </Inverter>
  </individual>
</population>
