<?xml version="1.0" encoding="UTF-8"?>
<!-- The thesis scenario with a robot model that changes from run to run (docs/simulator.md,
     "Model settings"), mild noise (docs/noise.md) and no exploration phase: the training world
     of examples/gp/deliver_robust.xml. Every run draws its own platform wait (0.5 to 1.5 s; the
     thesis' own simulator waits 1 s, SPEC none), group rule, nest offset of vhome,
     lifting-point radius, platform camera (from SPEC's 0.08 m square to more than the thesis
     simulator's 0.14 m x 0.2425 m) and load orientation (SPEC's, or turned to point at the
     nest as in the thesis simulator), so that a controller cannot depend on one model's
     details. The robots start anywhere from the middle of the arena to the nest wall and run
     the controller from the first step, as in the thesis simulator. -->
<Scenario name="robust" seed="1">
  <Robots count="16" xmin="0.125" xmax="2.2" ymin="-2.2" ymax="2.2"/>
  <Times explore="0" control="120"/>
  <Model platform_wait="0.5..1.5" group="atleast|exact" home_offset="0.6..1" lift_radius="0.03..0.05"
         camera_length="0.08..0.16" camera_width="0.08..0.26" load_turn="0|1.5707963267948966"/>
  <Noise proximity="0.02" range="0.02" bearing="0.05" miss="0.02" force="0.05" speed="0.02" loss="0.05"/>
  <Load porters="2" x="-1.5" y="-1.5" angle="0"/>
  <Load porters="2" x="-1.5" y="0" angle="0"/>
  <Load porters="2" x="-1.5" y="1.5" angle="0"/>
</Scenario>
