# A quick NEAT run on the swing-up (well under a minute): Table 3 parameters, the paper's point population.
extends: ../paper/acrobot_swingup_neat.yaml
experiment:
  name: quick_swingup_neat
algorithm:
  generations: 150
