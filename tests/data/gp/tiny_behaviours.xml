<?xml version="1.0" encoding="UTF-8"?>
<!-- A tiny evolution with examples/gp/deliver.xml's primitive set, for the evolve command's tests. -->
<evolution>
  <run generations="12" population="8" evals="2" threads="2" seed="3"/>
  <scenario file="tiny_scenario.xml"/>
  <breeding elite="2" p_param="0.200" p_point="0.200" p_subtree="0.200"/>
  <depth init_min="1" init_max="3" max="6"/>
  <primitives max_children="4">
    <functions>ReactiveSequence ReactiveFallback Inverter</functions>
    <terminals>Movcs Exploration Stop Attraction Position Home NeighbourCount FixedProbability Porter Nest LiftingPoint Item</terminals>
    <entries>pvote</entries>
  </primitives>
</evolution>
