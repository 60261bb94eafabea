<?xml version="1.0" encoding="UTF-8"?>
<!--
  Evolving a controller that also works in another simulator (docs/evolution.md, "Controllers
  that survive another world"): examples/gp/deliver.xml, trained in a world whose robot model
  changes from run to run (examples/scenarios/robust.xml: a platform wait of 0.5 to 1.5 s, the
  group rule, the nest offset of vhome and the lifting-point radius drawn per run, and mild
  noise). Controllers evolved with deliver.xml vote to lower a load for single control steps,
  which SPEC's platform obeys at once and the thesis' own simulator, which waits for a vote held
  for 1 s, never does; here such a controller never delivers.

    swarmbt evolve --config examples/gp/deliver_robust.xml --out runs/robust --seed 1

  Validation and final validation run in the same world (each of their seeds draws its model).
-->
<evolution>
  <!-- Generations until the budget: about 200 (the run stops before a generation that could
       take it past 16,000 simulations). -->
  <run generations="400" population="30" evals="2" threads="0" seed="1" budget="16000"/>
  <objective name="task"/>
  <scenario file="../scenarios/robust.xml"/>
  <breeding elite="3" crossover_fraction="0.800" p_inner="0.900" p_param="0.200" p_point="0.200" p_subtree="0.200"
            p_insert="0.800" p_delete="0.150" insert="rule" distinct="true" simplify="true"/>
  <bloat parsimony="none" max_size="30"/>
  <depth init_min="1" init_max="2" max="6" subtree_max="2"/>
  <primitives max_children="4">
    <functions>ReactiveSequence ReactiveFallback Inverter</functions>
    <terminals>Movcs Exploration Stop Attraction Position Home NeighbourCount FixedProbability Porter Nest LiftingPoint Item</terminals>
    <entries>pvote</entries>
  </primitives>
  <!-- The two best distinct individuals of every generation are simulated again on 16 fixed
       validation seeds (each genome once); best.xml is the best of them on those. -->
  <validation top="2" seeds="16"/>
  <!-- When the run is complete, the 4 genomes with the highest validation fitness (and a seeded
       run's seed) are simulated on 32 seeds nothing was chosen on; best.xml is the best of
       them over their 48 validation and final runs together. -->
  <final_validation top="4" seeds="32"/>
</evolution>
