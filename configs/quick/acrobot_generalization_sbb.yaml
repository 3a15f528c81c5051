# A quick generalization run (about a minute).
extends: ../paper/acrobot_generalization_sbb.yaml
experiment:
  name: quick_generalization_sbb
algorithm:
  generations: 300
