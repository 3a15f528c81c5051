# A level-1 policy tree as a router (docs/results.md "Beyond the paper"): `meta_hold: 0` holds the route a tree
# chooses on an episode's first observation for the whole episode, so level 1 hands each start to one level-0 host
# instead of switching hosts at every decision (scripts/combining.py: the hosts a paper champion can call solve, alone
# and together, two to three times the starts it solves). At the code-family setting (every mechanism of
# configs/paper/study_generalization_code_family.yaml), beside that study's SBB 0 and SBB 1 arms: the arms sbb0_all and
# sbb1_all here are the very runs of that study (copy its run folders in and the study reuses them), and the held arm
# continues the same level-0 runs. The same budget: 2000 generations, 16.8 M evaluations.
#   neuroevo study configs/beyond/study_generalization_router.yaml [--runs N] [--jobs N]
name: study_generalization_router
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
  - name: sbb1_all_held
    label: SBB 1 all five, held
    config: ../paper/acrobot_generalization_hsbb.yaml
    from: sbb0_all
    set: {algorithm.meta_hold: 0}
analysis:
  measures: [test_champion_solved, test_population_mean_solved, test_population_union_solved]
  paired: [[sbb1_all, sbb1_all_held], [sbb0_all, sbb1_all_held]]
  paper:
    sbb0_all: {generalization: 4.92}
    sbb1_all: {generalization: 7.95}
