# A small swing-up study (3 arms × 5 runs of the quick configs, a minute or two on 2 cores):
#   neuroevo study configs/quick/study_swingup.yaml
name: quick_study_swingup
runs: 5
set:
  experiment.test_every: 10
arms:
  - {name: sbb0, label: SBB 0, config: acrobot_swingup_sbb.yaml}
  - {name: sbb1, label: SBB 1, config: acrobot_swingup_hsbb.yaml}
  - {name: neat, label: NEAT, config: acrobot_swingup_neat.yaml}
analysis:
  measures: [swing_up_steps, test_champion_solved, test_population_mean_solved, test_population_union_solved]
  lower_is_better: [swing_up_steps]
  paired: [[sbb0, sbb1]]     # level 0 of SBB 1's run of seed s is SBB 0's run of seed s
  reference: 82
  reference_label: "Boone's A*"
