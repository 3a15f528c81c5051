# The champion chosen on validation starts, at the code-family setting, for SBB 0 and SBB 1, 30 seeds (issue 23's
# generalization marks; docs/results.md "Beyond the paper"). `champion: validation` only names the champion: each
# run's population is the one of the same seed in configs/paper/study_generalization_code_family.yaml (arms
# sbb0_all and sbb1_all), so the report compares champions of the very same populations with the faithful champion
# rule there. The two SBB 1 arms differ from SBB 0's in their second level only.
#   neuroevo study configs/beyond/study_generalization_validation.yaml [--runs N] [--jobs N]
name: study_generalization_validation
runs: 30
set:
  experiment.test_every: 50
  algorithm.point_fresh: 0.1
  algorithm.point_parent: key
  algorithm.point_removal: key
  algorithm.unique_bids: true
  algorithm.prune: true
  algorithm.points_per_level: true
  algorithm.champion: validation
arms:
  - {name: sbb0_all_val, label: SBB 0 all five + validation, config: ../paper/acrobot_generalization_sbb.yaml}
  - {name: sbb1_all_val, label: SBB 1 all five + validation, config: ../paper/acrobot_generalization_hsbb.yaml,
     from: sbb0_all_val}
analysis:
  measures: [test_champion_solved, test_population_mean_solved, test_population_union_solved]
  paired: [[sbb0_all_val, sbb1_all_val]]
  paper:
    sbb0_all_val: {generalization: 4.92}
    sbb1_all_val: {generalization: 7.95}
