# More, shorter levels in the same budget (docs/results.md "Beyond the paper"): a policy tree of four levels of 500
# generations against the code family's two levels of 1000, both 2000 generations and 16.8 M evaluations, every
# mechanism of configs/paper/study_generalization_code_family.yaml on. Each arm of the chain continues the one before
# it (`from`), so the chain's arms read the same trees level by level. The arms sbb0_all and sbb1_all are that
# study's very runs: copy its runs.csv (or run folders) into this study's --out folder and they are not run again.
# docs/data/beyond_generalization_levels/runs.csv is this study's record of 5 seeds (`--runs 5`; copy it
# in the same way).
#   neuroevo study configs/beyond/study_generalization_levels.yaml [--runs N] [--jobs N]
runs: 30
set:
  experiment.test_every: 50
  experiment.points_every: 10
  algorithm.point_fresh: 0.1
  algorithm.point_parent: key
  algorithm.point_removal: key
  algorithm.unique_bids: true
  algorithm.prune: true
  algorithm.points_per_level: true
arms:
  - {name: sbb0_all, label: SBB 0 all five, config: ../paper/acrobot_generalization_sbb.yaml}
  - {name: sbb1_all, label: SBB 1 all five, config: ../paper/acrobot_generalization_hsbb.yaml, from: sbb0_all}
  - name: l1_500
    label: 1 level of 500
    config: ../paper/acrobot_generalization_sbb.yaml
    set: {algorithm.generations: 500}
  - name: l2_500
    label: 2 levels of 500
    config: ../paper/acrobot_generalization_hsbb.yaml
    from: l1_500
    set: {algorithm.generations: 500}
  - name: l3_500
    label: 3 levels of 500
    config: ../paper/acrobot_generalization_hsbb.yaml
    from: l2_500
    set: {algorithm.generations: 500, algorithm.levels: 3}
  - name: l4_500
    label: 4 levels of 500
    config: ../paper/acrobot_generalization_hsbb.yaml
    from: l3_500
    set: {algorithm.generations: 500, algorithm.levels: 4}
  # The same four-level trees, their champion named on 100 validation starts (never the test set): the fourth level
  # again from the same three, so the population is l4_500's and only the champion may differ.
  - name: l4_500_val
    label: 4 levels of 500 + validation
    config: ../paper/acrobot_generalization_hsbb.yaml
    from: l3_500
    set: {algorithm.generations: 500, algorithm.levels: 4, algorithm.champion: validation}
analysis:
  measures: [test_champion_solved, test_population_mean_solved, test_population_union_solved]
  paired: [[sbb1_all, l4_500], [sbb1_all, l2_500], [l1_500, l2_500], [l2_500, l3_500], [l3_500, l4_500],
           [l4_500, l4_500_val], [sbb1_all, l4_500_val]]
  paper:
    sbb0_all: {generalization: 4.92}
    sbb1_all: {generalization: 7.95}
