<?xml version="1.0" encoding="UTF-8"?>
<!-- A thousand robots: the thesis scenario at eight times its size (40 m x 40 m, the same
     density of robots and loads), with 1,024 robots starting in the east, a grid of 192
     2-porter loads in the west, 24 3- and 4-porter loads scattered at random (from the
     scenario's seed) in the middle, and the nest along the whole east wall and part of the
     north wall. Robots clear of everything are moved by free flight rather than one Box2D
     island each (the same results, several times faster). docs/simulator.md describes every
     element. -->
<Scenario name="swarm1024" seed="1">
  <Arena width="40" height="40"/>
  <Nest radius="1">
    <Wall side="east" spacing="1"/>
    <Wall side="north" spacing="1" from="10" to="20"/>
  </Nest>
  <Robots count="1024" xmin="4" xmax="17.6" ymin="-17.6" ymax="17.6"/>
  <Physics free="direct"/>
  <Times explore="10" control="120"/>
  <LoadGrid porters="2" columns="8" rows="24" xmin="-20" xmax="-4" ymin="-18" ymax="18"/>
  <LoadScatter porters="3,4" count="24" xmin="-3" xmax="3" ymin="-18" ymax="18" angle="random" gap="0.3"/>
</Scenario>
