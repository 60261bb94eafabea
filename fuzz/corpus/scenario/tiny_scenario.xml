<?xml version="1.0" encoding="UTF-8"?>
<!-- A very short scenario for the evolve command's tests: one load, eight robots, 1 s + 12 s. -->
<Scenario name="tiny" seed="1">
  <Robots count="8" xmin="0.5" xmax="2.2" ymin="-1.5" ymax="1.5"/>
  <Times explore="1" control="12"/>
  <Load porters="2" x="0" y="0" angle="1.5708"/>
</Scenario>
