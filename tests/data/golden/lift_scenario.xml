<?xml version="1.0" encoding="UTF-8"?>
<!-- The golden-output test's scenario: one 2-porter load close to the robots, eight robots,
     2 s + 30 s, long enough for the reference controller to lift the load. -->
<Scenario name="lift" seed="1">
  <Robots count="8" xmin="0.5" xmax="2.2" ymin="-1.0" ymax="1.0"/>
  <Times explore="2" control="30"/>
  <Load porters="2" x="0" y="0" angle="1.5708"/>
</Scenario>
