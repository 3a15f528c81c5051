# CartPole-v1 through the Gymnasium bridge, with NEAT (Table 3 parameters but for the population and points).
experiment:
  name: gym_cartpole_neat
  seed: 1
task:
  name: gymnasium
  id: CartPole-v1
algorithm:
  name: neat
  generations: 30
  population: 60
  point_population: 10
  point_gap: 5
