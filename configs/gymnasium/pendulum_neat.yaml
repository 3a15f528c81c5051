# Gymnasium's Pendulum-v1 with NEAT acting in the box itself (one output, the torque).
experiment:
  name: gym_pendulum_neat
  seed: 1
task:
  name: gymnasium
  id: Pendulum-v1
  return_low: -3300
algorithm:
  name: neat
  generations: 30
  population: 60
  point_population: 10
  point_gap: 5
