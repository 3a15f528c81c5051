# NEAT on Markov double pole balancing with velocities (Stanley & Miikkulainen 2002: about 3 600 evaluations).
experiment:
  name: neat_double_pole
  seed: 1
task:
  name: double_pole
algorithm:
  name: neat
  generations: 200
  population: 150
  point_population: 1
  point_gap: 0
  stop_when_solved: true
