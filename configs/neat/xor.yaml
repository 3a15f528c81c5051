# NEAT on XOR, the classic validation, set up as NEAT 1.2.1's xor_test (experiments.cpp, test.ne): the network is
# flushed before each pattern (task.flush, the default) and relaxed to its depth (each pattern held for task.hold
# decisions); test.ne turns off toggle-enable, gene re-enabling and recurrent links, the rest is Table 3. Add node
# favours old genes in small genomes (the rule 1.2.1 ships disabled; docs/neat.md has both measured). Stanley &
# Miikkulainen (2002) report 100 of 100 runs solved, 4 755 evaluations on average, the slowest in 90 generations;
# the budget here is 300 generations (1.2.1's xor_test stops at 100). One point (XOR has a single "start"), so an
# evaluation is one genome on the four patterns.
experiment:
  name: neat_xor
  seed: 1
task:
  name: xor
algorithm:
  name: neat
  generations: 300
  population: 150
  point_population: 1
  point_gap: 0
  p_toggle: 0.0
  p_reenable: 0.0
  p_recurrent_link: 0.0
  add_node_old_genes: true  # not 1.2.1's shipped rule: measured better, docs/neat.md
  bias: 1.0
  stop_when_solved: true
