# NEAT on Markov double pole balancing with velocities, set up as NEAT 1.2.1's pole2_test with velocity
# (experiments.cpp, pole2_markov.ne): a bias input of 0.5, toggle-enable, gene re-enabling and recurrent links off,
# the rest is Table 3; at most 100 generations. Add node favours old genes in small genomes (the rule 1.2.1 ships
# disabled; docs/neat.md has both measured). Stanley & Miikkulainen (2002): about 3 600 evaluations on average.
experiment:
  name: neat_double_pole
  seed: 1
task:
  name: double_pole
algorithm:
  name: neat
  generations: 100
  population: 150
  point_population: 1
  point_gap: 0
  p_toggle: 0.0
  p_reenable: 0.0
  p_recurrent_link: 0.0
  add_node_old_genes: true  # not 1.2.1's shipped rule: measured better, docs/neat.md
  bias: 0.5
  stop_when_solved: true
