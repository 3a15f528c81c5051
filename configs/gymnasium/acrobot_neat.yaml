# Gymnasium's Acrobot-v1 with NEAT.
experiment:
  name: gym_acrobot_neat
  seed: 1
task:
  name: gymnasium
  id: Acrobot-v1
  return_low: -500
algorithm:
  name: neat
  generations: 30
  population: 60
  point_population: 10
  point_gap: 5
