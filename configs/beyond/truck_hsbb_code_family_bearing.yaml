# SBB 2 levels on the truck's generalization setting (configs/truck/hsbb_uniform.yaml) with the SBB code family's
# five mechanisms (docs/decisions.md, "The SBB code family's mechanisms") and the dock's bearing from the trailer's
# rear as a fifth observation (task.observe_bearing; docs/decisions.md, "Beyond the paper"): the best truck
# configuration found, docking from 92.1 of the 100 test starts over 10 runs against 83.1 for the faithful SBB
# 2 levels. configs/beyond/study_truck_bearing.yaml runs it as the arm hsbb_cf_b, from sbb_cf_b's level 0
# (docs/results.md).
#   NEUROEVO_PLUGIN_PATH=build/plugins neuroevo run configs/beyond/truck_hsbb_code_family_bearing.yaml [--seed N]
extends: ../truck/hsbb_uniform.yaml
experiment:
  name: beyond_truck_hsbb_code_family_bearing
task:
  observe_bearing: true
algorithm:
  point_fresh: 0.1
  point_parent: key
  point_removal: key
  unique_bids: true
  prune: true
  points_per_level: true
