# SBB 0 of the paper's generalization experiment with one change: the policies also observe the Acrobot's
# energy_to_go, the mechanical energy it lacks to stand upright at rest (task.observe_energy; docs/decisions.md,
# "Beyond the paper"). configs/beyond/study_generalization_energy.yaml runs it as the arm sbb0_e against the paper's
# arms (docs/results.md).
#   neuroevo run configs/beyond/acrobot_generalization_sbb_energy.yaml [--seed N]
extends: ../paper/acrobot_generalization_sbb.yaml
experiment:
  name: beyond_generalization_sbb_energy
task:
  observe_energy: true
