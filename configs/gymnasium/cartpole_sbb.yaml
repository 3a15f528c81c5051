# CartPole-v1 through the Gymnasium bridge (gymnasium must be importable: plugins/python/README.md), with SBB.
# A point is a seed: each generation's hosts meet 10 seeded episodes; the champion is tested on 100 held-out seeds,
# and the task is solved when their mean return reaches the environment's reward_threshold (475).
experiment:
  name: gym_cartpole_sbb
  seed: 1
task:
  name: gymnasium
  id: CartPole-v1
algorithm:
  name: sbb
  generations: 50
  host_population: 60
  host_gap: 30
  point_population: 10
  point_gap: 5
