# Generalization experiment, SBB with one level: uniform start points (p_pf = 0), judged on 200 test starts.
extends: acrobot_swingup_sbb.yaml
experiment:
  name: paper_generalization_sbb
task:
  name: acrobot_generalization
  p_pf: 0.0
