<?xml version="1.0" encoding="UTF-8"?>
<!--
  examples/gp/deliver.xml under noise (docs/noise.md, "Evolving under noise"): every simulation,
  validation included, runs examples/scenarios/noisy.xml (10 % message loss, sensor, camera and
  motor noise). Everything else is deliver.xml's; its notes follow.

    swarmbt evolve --config examples/gp/deliver_noisy.xml --out runs/deliver-noisy --seed 1

  Evolving a controller that delivers the loads: the way to evolve a working controller
  (docs/evolution.md, "Evolving controllers that deliver"). Within the thesis' budget of 16,000
  simulations of 130 s (validation runs included), from random trees, without Pick or Place.

    swarmbt evolve --config examples/gp/deliver.xml --out runs/deliver --seed 1

  What differs from the thesis setup (examples/gp/thesis.xml), and why:
  - the task objective instead of F: delivered loads outrank carried ones, which outrank
    covered ones; sooner is better (sim/task_objective.h);
  - best.xml chosen on 16 validation seeds that selection never sees;
  - rule insertion: a mutation that adds "if condition, do action" branches, the unit a
    behaviour tree is made of, in 8 of 10 crossover offspring; branch deletion; every offspring distinct
    from the others;
  - every offspring simplified (what can never run and nodes that change nothing removed, its
    behaviour kept exactly), so that the size limit leaves room for the next rule;
  - no covariant parsimony (it cancels the advantage of any improvement that needs a larger
    tree, which made thesis runs collapse), a size limit instead;
  - the primitive set of the behaviour library: its behaviours and conditions (as in the
    thesis, without Recruitment and RecruiterCount) and Movcs, the one node that writes the
    platform vote, under reactive control nodes; none of the low-level vector nodes;
  - 30 individuals evaluated on 2 seeds each: more variety per simulation.
-->
<evolution>
  <!-- Generations until the budget: about 200 (the run stops before a generation that could
       take it past 16,000 simulations). -->
  <run generations="400" population="30" evals="2" threads="0" seed="1" budget="16000"/>
  <objective name="task"/>
  <scenario file="../scenarios/noisy.xml"/>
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
