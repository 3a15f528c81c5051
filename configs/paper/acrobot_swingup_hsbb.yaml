# Swing-up experiment with a two-level policy tree ("SBB 1"): 1 000 generations per level, 16.8 M evaluations.
extends: acrobot_swingup_sbb.yaml
experiment:
  name: paper_swingup_hsbb
algorithm:
  name: hsbb
  levels: 2
