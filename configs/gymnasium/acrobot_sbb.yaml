# Gymnasium's Acrobot-v1 (reward -1 per decision until the tip rises above the bar, at most 500): SBB.
# The outcome is the return + 500 (return_low: the worst return), so that it is never negative.
experiment:
  name: gym_acrobot_sbb
  seed: 1
task:
  name: gymnasium
  id: Acrobot-v1
  return_low: -500
algorithm:
  name: sbb
  generations: 50
  host_population: 60
  host_gap: 30
  point_population: 10
  point_gap: 5
