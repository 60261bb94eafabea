<?xml version="1.0" encoding="UTF-8"?>
<!-- The thesis scenario in which 2 of the 16 robots, chosen at random, stop for good at random
     times of the controller phase (docs/noise.md, "Failures"). -->
<Scenario name="failures" seed="1">
  <Times explore="10" control="120"/>
  <Failures robots="2"/>
  <Load porters="2" x="-1.5" y="-1.5" angle="0"/>
  <Load porters="2" x="-1.5" y="0" angle="0"/>
  <Load porters="2" x="-1.5" y="1.5" angle="0"/>
</Scenario>
