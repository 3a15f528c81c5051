# SBB 1 at the code-family setting (configs/paper/acrobot_generalization_hsbb_code_family.yaml: all five of the SBB
# code family's mechanisms) with the Acrobot's energy_to_go as a fifth observation (task.observe_energy;
# docs/decisions.md, "Beyond the paper"). configs/beyond/study_generalization_energy.yaml runs it as the arm
# sbb1_all_e, from sbb0_all_e's level 0, against the paper's arms (docs/results.md).
#   neuroevo run configs/beyond/acrobot_generalization_hsbb_energy.yaml [--seed N]
extends: ../paper/acrobot_generalization_hsbb_code_family.yaml
experiment:
  name: beyond_generalization_hsbb_energy
task:
  observe_energy: true
