<?xml version="1.0" encoding="UTF-8"?>
<!-- The thesis scenario with the "moderate" noise of docs/noise.md: 10 % message loss, camera
     range and bearing noise, missed detections, distance-sensor and motor noise. -->
<Scenario name="noisy" seed="1">
  <Times explore="10" control="120"/>
  <Noise proximity="0.05" range="0.05" bearing="0.1" miss="0.05" force="0.05" speed="0.05" loss="0.1"/>
  <Load porters="2" x="-1.5" y="-1.5" angle="0"/>
  <Load porters="2" x="-1.5" y="0" angle="0"/>
  <Load porters="2" x="-1.5" y="1.5" angle="0"/>
</Scenario>
