# Generalization experiment with a two-level policy tree.
extends: acrobot_generalization_sbb.yaml
experiment:
  name: paper_generalization_hsbb
algorithm:
  name: hsbb
  levels: 2
