# Islands under the strict capture rule (both velocities below 0.3 rad/s; docs/results.md "Beyond the paper"): 8
# independent SBB 0 populations of 250 generations each in one run (SBB 1's budget, 16.8 M evaluations), the run's
# champion the island champion with the fastest swing-up from the hanging start, against one SBB 0 population with
# the same budget (2000 generations), 30 seeds each; the mark is Boone's A* at 82 decisions.
#   neuroevo study configs/beyond/study_swingup_islands_strict.yaml [--runs N] [--jobs N]
name: study_swingup_islands_strict
runs: 30
set:
  task.velocity_rule: all
arms:
  - {name: sbb0_2000, label: "SBB 0 2000 generations, strict", config: ../paper/acrobot_swingup_sbb.yaml,
     set: {algorithm.generations: 2000}}
  - name: islands8
    label: SBB 0, 8 islands × 250 generations, strict
    config: ../paper/acrobot_swingup_sbb.yaml
    set: {experiment.islands: 8, experiment.island_champion: success_point, algorithm.generations: 250}
analysis:
  measures: [swing_up_steps]
  lower_is_better: [swing_up_steps]
  paired: [[sbb0_2000, islands8]]
  success: solved
  reference: 82
  reference_label: "Boone's A*"
