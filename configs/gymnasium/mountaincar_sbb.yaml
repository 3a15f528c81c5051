# Gymnasium's MountainCar-v0 (reward -1 per decision until the car reaches the flag, at most 200): SBB.
experiment:
  name: gym_mountaincar_sbb
  seed: 1
task:
  name: gymnasium
  id: MountainCar-v0
  return_low: -200
algorithm:
  name: sbb
  generations: 50
  host_population: 60
  host_gap: 30
  point_population: 10
  point_gap: 5
