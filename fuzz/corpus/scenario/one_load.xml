<?xml version="1.0" encoding="UTF-8"?>
<!-- A small instance for trying a controller quickly: one 2-porter load in the middle of the
     arena with its long axis along X, ten robots, a minute and a half. -->
<Scenario name="one_load" seed="1">
  <Robots count="10" xmin="1.0" xmax="2.2" ymin="-1.5" ymax="1.5"/>
  <Times explore="5" control="90"/>
  <Load porters="2" x="0" y="0" angle="1.5708"/>
</Scenario>
