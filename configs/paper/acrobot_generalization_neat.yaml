# The paper's NEAT baseline on the generalization experiment (p_pf = 0).
extends: acrobot_swingup_neat.yaml
experiment:
  name: paper_generalization_neat
task:
  name: acrobot_generalization
  p_pf: 0.0
