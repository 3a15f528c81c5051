# The paper's swing-up experiment (§4.3, Fig. 2): SBB 0, SBB 1 and NEAT, 100 runs each, with its statistics.
#   neuroevo study configs/paper/study_swingup.yaml [--runs N] [--jobs N]
# Every run is the arm's paper config with its own seed (1 … 100); the champion's test-set count is logged every 50
# generations (never used for selection). The paper's figures (§4.3) are compared in the report.
name: study_swingup
runs: 100
set:
  experiment.test_every: 50
arms:
  - {name: sbb0, label: SBB 0, config: acrobot_swingup_sbb.yaml}
  - {name: sbb1, label: SBB 1, config: acrobot_swingup_hsbb.yaml, from: sbb0}
  - {name: neat, label: NEAT, config: acrobot_swingup_neat.yaml}
analysis:
  measures: [swing_up_steps, test_champion_solved, test_population_mean_solved, test_population_union_solved]
  lower_is_better: [swing_up_steps]
  paired: [[sbb0, sbb1]]     # level 0 of SBB 1's run of seed s is SBB 0's run of seed s
  success: solved
  reference: 82
  reference_label: "Boone's A*"
  paper:
    sbb0: {success: 0.95, swing_up_steps: 102}
    sbb1: {success: 0.95, swing_up_steps: 103}
    neat: {success: 0.70, swing_up_steps: 115}
