<?xml version="1.0" encoding="UTF-8"?>
<!--
  The thesis' evolution setup (§9 Table 9.1 with the changes of §10): the default of
  `swarmbt evolve`. Every element and attribute is optional; what is left out takes the value
  written here. docs/evolution.md describes each parameter and the command that uses this file.
-->
<evolution>
  <!-- generations 0..199, N = 20 individuals, each simulated n_evals = 4 times per generation
       (the same 4 seeds for everyone in a generation); threads 0 = all cores. -->
  <run generations="200" population="20" evals="4" threads="0" seed="1"/>
  <!-- No file: the built-in thesis scenario (SPEC §11): three 2-porter loads, 16 robots,
       t_explore = 10 s of Exploration, then t_sim = 120 s of the controller. -->
  <scenario t_sim="120.000" t_explore="10.000"/>
  <!-- n_elite elites, round(f_crossover * N) crossover offspring (then mutated with p_param,
       p_point, p_subtree), the rest rank-selected copies. -->
  <breeding elite="3" crossover_fraction="0.700" p_inner="0.900" p_param="0.050" p_point="0.050" p_subtree="0.100"/>
  <!-- Depths in edges of the evolved subtree (the frame adds one): ramped half-and-half over
       [init_min, init_max] ([1, 5] in §10), no offspring deeper than max, subtrees of subtree
       mutation at most subtree_max deep. -->
  <depth init_min="1" init_max="5" max="10" subtree_max="2"/>
  <!-- §10 removed Recruitment, RecruiterCount and the entries vrecr, sr. -->
  <primitives max_children="4">
    <functions>ReactiveSequence ReactiveFallback Sequence Fallback Inverter ForceSuccess ForceFailure Repeat</functions>
    <terminals>Movcs Movcv Movpv Mulas Mulav Rotav Ifprob Ifsect AlwaysSuccess AlwaysFailure Exploration Stop Attraction Position Home NeighbourCount FixedProbability Porter Nest LiftingPoint Item</terminals>
    <entries>vprox vattr vhome vlift sn sp pvote vvote szero vzero sscr vscr</entries>
  </primitives>
</evolution>
