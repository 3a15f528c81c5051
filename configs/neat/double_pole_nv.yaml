# NEAT on non-Markov double pole balancing (no velocity inputs), set up as NEAT 1.2.1's pole2_test without velocity
# (experiments.cpp, p2nv.ne): 1 000 genomes, Gruau's damping fitness on one 1 000-decision episode, a bias input of
# 0.5, and NEAT's own parameters for this task. A generation's candidate (NEAT 1.2.1's choice among the species
# champions) is solved when it balances 100 000 decisions and then at least 200 of the 625 test starts. Stanley &
# Miikkulainen (2002): 33 184 evaluations on average, the solutions balancing 286 of 625 test starts.
experiment:
  name: neat_double_pole_nv
  seed: 1
task:
  name: double_pole_nv
algorithm:
  name: neat
  generations: 200
  population: 1000
  point_population: 1
  point_gap: 0
  weight_mutation_power: 1.8
  c3: 3.0
  compatibility_threshold: 4.0
  survival_threshold: 0.4
  p_weights: 0.8
  p_toggle: 0.1
  p_reenable: 0.05
  p_add_node: 0.01
  p_add_link: 0.3
  p_recurrent_link: 0.2
  bias: 0.5
  stop_when_solved: true
