# The two-level policy tree of the generalization experiment at the SBB code family's setting
# (acrobot_generalization_sbb_code_family.yaml, whose level 0 it is; docs/decisions.md, "the SBB code family").
extends: acrobot_generalization_sbb_code_family.yaml
experiment:
  name: paper_generalization_hsbb_code_family
algorithm:
  name: hsbb
  levels: 2
