<?xml version="1.0" encoding="UTF-8"?>
<!-- One 3-porter and one 4-porter load on the west side, 16 robots starting in the east.
     The nest markers are the default five on the east wall. -->
<Scenario name="mixed" seed="1">
  <Arena width="5" height="5"/>
  <Robots count="16" xmin="0.5" xmax="2.2" ymin="-2.2" ymax="2.2"/>
  <Times explore="10" control="180"/>
  <Load porters="3" x="-1.4" y="1.1" angle="0"/>
  <Load porters="4" x="-1.4" y="-1.1" angle="0"/>
</Scenario>
