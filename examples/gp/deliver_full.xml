<?xml version="1.0" encoding="UTF-8"?>
<!--
  examples/gp/deliver.xml with the thesis' whole primitive set (docs/evolution.md, "The thesis'
  own primitive set"): every control node and decorator (the memory nodes Sequence and Fallback,
  ForceSuccess, ForceFailure, Repeat), the low-level nodes (Movcs, Movcv, Movpv, Mulas, Mulav,
  Rotav, Ifprob, Ifsect, AlwaysSuccess, AlwaysFailure), the behaviours and conditions, and all
  twelve entries of examples/gp/thesis.xml. Everything else is deliver.xml's: the task
  objective, rule insertion and deletion, simplification, distinct offspring, the size limit,
  validation and final validation, within the thesis' budget of 16,000 simulations.

    swarmbt evolve --config examples/gp/deliver_full.xml --out runs/deliver-full --seed 1
-->
<evolution>
  <run generations="400" population="30" evals="2" threads="0" seed="1" budget="16000"/>
  <objective name="task"/>
  <scenario t_sim="120.000" t_explore="10.000"/>
  <breeding elite="3" crossover_fraction="0.800" p_inner="0.900" p_param="0.200" p_point="0.200" p_subtree="0.200"
            p_insert="0.800" p_delete="0.150" insert="rule" distinct="true" simplify="true"/>
  <bloat parsimony="none" max_size="30"/>
  <depth init_min="1" init_max="2" max="6" subtree_max="2"/>
  <primitives max_children="4">
    <functions>ReactiveSequence ReactiveFallback Sequence Fallback Inverter ForceSuccess ForceFailure Repeat</functions>
    <terminals>Movcs Movcv Movpv Mulas Mulav Rotav Ifprob Ifsect AlwaysSuccess AlwaysFailure Exploration Stop Attraction Position Home NeighbourCount FixedProbability Porter Nest LiftingPoint Item</terminals>
    <entries>vprox vattr vhome vlift sn sp pvote vvote szero vzero sscr vscr</entries>
  </primitives>
  <validation top="2" seeds="16"/>
  <final_validation top="4" seeds="32"/>
</evolution>
