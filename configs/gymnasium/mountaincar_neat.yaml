# Gymnasium's MountainCar-v0 with NEAT.
experiment:
  name: gym_mountaincar_neat
  seed: 1
task:
  name: gymnasium
  id: MountainCar-v0
  return_low: -200
algorithm:
  name: neat
  generations: 30
  population: 60
  point_population: 10
  point_gap: 5
