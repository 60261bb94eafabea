<?xml version="1.0" encoding="UTF-8"?>
<!-- The thesis' evolution scenario (SPEC §11, thesis Figure 9.1); also the built-in default.
     Lengths in metres, angles in radians, times in seconds. -->
<Scenario name="thesis" seed="1">
  <Arena width="5" height="5"/>
  <Nest radius="1">
    <Marker x="2.5" y="-2"/>
    <Marker x="2.5" y="-1"/>
    <Marker x="2.5" y="0"/>
    <Marker x="2.5" y="1"/>
    <Marker x="2.5" y="2"/>
  </Nest>
  <Robots count="16" xmin="0.5" xmax="2.2" ymin="-2.2" ymax="2.2"/>
  <Times explore="10" control="120"/>
  <Load porters="2" x="-1.5" y="-1.5" angle="0"/>
  <Load porters="2" x="-1.5" y="0" angle="0"/>
  <Load porters="2" x="-1.5" y="1.5" angle="0"/>
</Scenario>
