# The README's main job: a short SBB swing-up run on the Acrobot (about 10 s on 2 cores).
# Paper parameters (Table 2) except fewer generations; configs/paper/acrobot_swingup_sbb.yaml is the full run.
experiment:
  name: quick_swingup_sbb
  seed: 1
task:
  name: acrobot_swingup
algorithm:
  name: sbb
  generations: 400
