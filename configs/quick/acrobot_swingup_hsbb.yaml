# A quick two-level run (well under a minute): 150 generations per level at the paper's population sizes.
extends: ../paper/acrobot_swingup_hsbb.yaml
experiment:
  name: quick_swingup_hsbb
algorithm:
  generations: 150
