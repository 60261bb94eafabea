<?xml version="1.0" encoding="UTF-8"?>
<!-- The thesis scenario with a robot model that changes from run to run (docs/simulator.md,
     "Model settings"), and mild noise (docs/noise.md): the training world of
     examples/gp/deliver_robust.xml. Every run draws its own platform wait (0.5 to 1.5 s; the
     thesis' simulator waits 1 s, SPEC none), group rule, nest offset of vhome and
     lifting-point radius, so that a controller cannot depend on one model's details. -->
<Scenario name="robust" seed="1">
  <Times explore="10" control="120"/>
  <Model platform_wait="0.5..1.5" group="atleast|exact" home_offset="0.6..1" lift_radius="0.03..0.05"/>
  <Noise proximity="0.02" range="0.02" bearing="0.05" miss="0.02" force="0.05" speed="0.02" loss="0.05"/>
  <Load porters="2" x="-1.5" y="-1.5" angle="0"/>
  <Load porters="2" x="-1.5" y="0" angle="0"/>
  <Load porters="2" x="-1.5" y="1.5" angle="0"/>
</Scenario>
