# Islands on the swing-up (docs/results.md "Beyond the paper"): 16 independent SBB 0 populations of 125 generations
# each in one run (16 × 125 = 2000 generations, SBB 1's budget of 16.8 M evaluations), the run's champion the island
# champion with the fastest episode from the hanging start (a training point: p_pf = 0.5 of all new points), beside
# the paper's SBB 0 (8.4 M) and SBB 1 (16.8 M). Island 0 of seed s runs on seed s, so it is SBB 0's run of seed s cut
# at 125 generations.
#   neuroevo study configs/beyond/study_swingup_islands.yaml [--runs N] [--jobs N]
name: study_swingup_islands
runs: 30
arms:
  - {name: sbb0, label: SBB 0, config: ../paper/acrobot_swingup_sbb.yaml}
  - {name: sbb1, label: SBB 1, config: ../paper/acrobot_swingup_hsbb.yaml, from: sbb0}
  - name: islands16
    label: SBB 0, 16 islands × 125 generations
    config: ../paper/acrobot_swingup_sbb.yaml
    set: {experiment.islands: 16, experiment.island_champion: success_point, algorithm.generations: 125}
analysis:
  measures: [swing_up_steps]
  lower_is_better: [swing_up_steps]
  paired: [[sbb0, islands16], [sbb1, islands16]]
  success: solved
  reference: 82
  reference_label: "Boone's A*"
