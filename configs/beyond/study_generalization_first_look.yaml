# A first look beyond the paper on the Acrobot's generalization (issue 23, docs/results.md "Beyond the paper"):
# 5 seeds per arm; the paper's SBB 0 and the SBB code family's five mechanisms (configs/paper/
# study_generalization_code_family.yaml, arms sbb0 and sbb0_all, the same seeds), each with
#   champion: validation   the champion is the host that solves the most of 100 validation starts (never the test
#                          set) at the last generation; it only names the champion, the populations are the same
#   host_fitness: solved   selection ranks hosts by competitive sharing of the points they solve, then by Eq. 1
#   neuroevo study configs/beyond/study_generalization_first_look.yaml [--runs N] [--jobs N]
name: study_generalization_first_look
runs: 5
set:
  experiment.test_every: 50
arms:
  - name: sbb0_val
    label: SBB 0 validation
    config: ../paper/acrobot_generalization_sbb.yaml
    set: {algorithm.champion: validation}
  - name: sbb0_all_val
    label: SBB 0 all five + validation
    config: ../paper/acrobot_generalization_sbb.yaml
    set: {algorithm.point_fresh: 0.1, algorithm.point_parent: key, algorithm.point_removal: key,
          algorithm.unique_bids: true, algorithm.prune: true, algorithm.points_per_level: true,
          algorithm.champion: validation}
  - name: sbb0_solved
    label: SBB 0 host_fitness solved + validation
    config: ../paper/acrobot_generalization_sbb.yaml
    set: {algorithm.host_fitness: solved, algorithm.champion: validation}
  - name: sbb0_all_solved
    label: SBB 0 all five + host_fitness solved + validation
    config: ../paper/acrobot_generalization_sbb.yaml
    set: {algorithm.point_fresh: 0.1, algorithm.point_parent: key, algorithm.point_removal: key,
          algorithm.unique_bids: true, algorithm.prune: true, algorithm.points_per_level: true,
          algorithm.champion: validation, algorithm.host_fitness: solved}
analysis:
  measures: [test_champion_solved, test_population_mean_solved, test_population_union_solved]
