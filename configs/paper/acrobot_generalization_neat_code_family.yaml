# NEAT on the generalization experiment with the SBB code family's point population
# (acrobot_generalization_sbb_code_family.yaml): 10 % fresh points, and SCM's point key picking the parents and the
# points that go. The mechanisms of SBB's hosts (unique bids, pruning) and the per-level reset have no NEAT
# counterpart. docs/decisions.md, "the SBB code family".
extends: acrobot_generalization_neat.yaml
experiment:
  name: paper_generalization_neat_code_family
algorithm:
  point_fresh: 0.1
  point_parent: key
  point_removal: key
