<?xml version="1.0" encoding="UTF-8"?>
<!-- The continuous task of the thesis' later code: the thesis arena and loads, but a delivered
     load reappears at once at its start pose, so deliveries per run are unbounded; ten minutes
     of controller time. F, normalised, lifted and delivered are of each load's first life;
     `swarmbt simulate` also reports the deliveries (docs/simulator.md, "The continuous task"). -->
<Scenario name="continuous" seed="1">
  <Arena width="5" height="5"/>
  <Nest radius="1">
    <Marker x="2.5" y="-2"/>
    <Marker x="2.5" y="-1"/>
    <Marker x="2.5" y="0"/>
    <Marker x="2.5" y="1"/>
    <Marker x="2.5" y="2"/>
  </Nest>
  <Robots count="16" xmin="0.5" xmax="2.2" ymin="-2.2" ymax="2.2"/>
  <Times explore="10" control="600"/>
  <Task continuous="true"/>
  <Load porters="2" x="-1.5" y="-1.5" angle="0"/>
  <Load porters="2" x="-1.5" y="0" angle="0"/>
  <Load porters="2" x="-1.5" y="1.5" angle="0"/>
</Scenario>
