# A quick end-to-end run of the baseline on the swing-up task (a few seconds).
experiment:
  name: quick_swingup_random
  seed: 1
task:
  name: acrobot_swingup
algorithm:
  name: random_search
  generations: 30
  samples: 8
  points: 20
