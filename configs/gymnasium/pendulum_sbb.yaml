# Gymnasium's Pendulum-v1 (a torque in [-2, 2], 200 decisions, reward -(θ² + 0.1 θ̇² + 0.001 u²) ≥ -16.3): SBB
# through the discretization adapter (action_levels: 5 torques). Pendulum has no reward_threshold: no goal.
experiment:
  name: gym_pendulum_sbb
  seed: 1
task:
  name: gymnasium
  id: Pendulum-v1
  action_levels: 5
  return_low: -3300
algorithm:
  name: sbb
  generations: 50
  host_population: 60
  host_gap: 30
  point_population: 10
  point_gap: 5
