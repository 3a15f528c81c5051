# A quick NEAT generalization run (well under a minute).
extends: ../paper/acrobot_generalization_neat.yaml
experiment:
  name: quick_generalization_neat
algorithm:
  generations: 40
