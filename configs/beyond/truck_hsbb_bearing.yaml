# SBB 2 levels on the truck's generalization setting (configs/truck/hsbb_uniform.yaml) with the dock's bearing from
# the trailer's rear as a fifth observation (task.observe_bearing; docs/decisions.md, "Beyond the paper").
# configs/beyond/study_truck_bearing.yaml runs it as the arm hsbb_b, from sbb_b's level 0, against the faithful arms
# (docs/results.md).
#   NEUROEVO_PLUGIN_PATH=build/plugins neuroevo run configs/beyond/truck_hsbb_bearing.yaml [--seed N]
extends: ../truck/hsbb_uniform.yaml
experiment:
  name: beyond_truck_hsbb_bearing
task:
  observe_bearing: true
