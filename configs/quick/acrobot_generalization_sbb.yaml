# A quick generalization run (well under a minute: with p_pf = 0 nearly every outcome is a fresh episode).
extends: ../paper/acrobot_generalization_sbb.yaml
experiment:
  name: quick_generalization_sbb
algorithm:
  generations: 120
