# The generalization experiment as the SBB code family runs its point population and its hosts (Lichodzijewski's
# SCM, GitHub DanielArndt/scm; docs/decisions.md, "the SBB code family"); the paper's text read literally is
# acrobot_generalization_sbb.yaml, which stays the default. All five mechanisms:
#   point_fresh 0.1          10 % of new points are fresh draws from the initial distribution
#   point_parent/removal key SCM's point key picks the parents and the points that go
#   points_per_level         a fresh point population for each level
#   unique_bids              a new symbiont must bid unlike every other one
#   prune                    members that never won a bid leave their host
# The code-family study (configs/paper/study_generalization_code_family.yaml, docs/results.md) runs this setting
# against the literal one: it is the one that lands on the paper's generalization figures.
extends: acrobot_generalization_sbb.yaml
experiment:
  name: paper_generalization_sbb_code_family
algorithm:
  point_fresh: 0.1
  point_parent: key
  point_removal: key
  points_per_level: true
  unique_bids: true
  prune: true
