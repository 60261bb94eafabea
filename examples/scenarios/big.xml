<?xml version="1.0" encoding="UTF-8"?>
<!-- Big loads (issue 15): one 6-porter and one 8-porter frame on the west side, 24 robots
     starting in the east, 450 s. The far porters of a load do not hear each other, so its
     porters agree by flooding (docs/simulator.md, "Flooded agreement"). The nest markers are
     the default five on the east wall. -->
<Scenario name="big" seed="1">
  <Arena width="7" height="7"/>
  <Robots count="24" xmin="1" xmax="3.2" ymin="-3.2" ymax="3.2"/>
  <Times explore="10" control="450"/>
  <Load porters="6" x="-1.4" y="1.6" angle="0"/>
  <Load porters="8" x="-1.4" y="-1.6" angle="0"/>
</Scenario>
