# The Acrobot's energy as a fifth observation (task.observe_energy; docs/decisions.md, "Beyond the paper"), against
# the paper's arms and the code family's at the same or a smaller budget: SBB 0 8.4 M and SBB 1 16.8 M evaluations
# per run, the test set never used for training or selection. The arms sbb0, sbb1, sbb0_all, sbb1_all and neat are
# configs/paper/study_generalization_code_family.yaml's very runs: copy its runs.csv (or run folders) into this
# study's --out folder and they are not run again (docs/data/beyond_generalization_energy/ holds this study's
# finished record, 30 runs per arm; copy it in the same way).
#   neuroevo study configs/beyond/study_generalization_energy.yaml [--runs N] [--jobs N]
name: study_generalization_energy
runs: 30
set:
  experiment.test_every: 50
  experiment.points_every: 10
arms:
  - {name: sbb0, label: SBB 0, config: ../paper/acrobot_generalization_sbb.yaml}
  - {name: sbb1, label: SBB 1, config: ../paper/acrobot_generalization_hsbb.yaml, from: sbb0}
  - {name: neat, label: NEAT, config: ../paper/acrobot_generalization_neat.yaml}
  - name: sbb0_all
    label: SBB 0 all five
    config: ../paper/acrobot_generalization_sbb.yaml
    set: {algorithm.point_fresh: 0.1, algorithm.point_parent: key, algorithm.point_removal: key,
          algorithm.unique_bids: true, algorithm.prune: true, algorithm.points_per_level: true}
  - name: sbb1_all
    label: SBB 1 all five
    config: ../paper/acrobot_generalization_hsbb.yaml
    from: sbb0_all
    set: {algorithm.point_fresh: 0.1, algorithm.point_parent: key, algorithm.point_removal: key,
          algorithm.unique_bids: true, algorithm.prune: true, algorithm.points_per_level: true}
  # The same arms with the energy observation.
  - {name: sbb0_e, label: SBB 0 + energy, config: ../paper/acrobot_generalization_sbb.yaml,
     set: {task.observe_energy: true}}
  - {name: neat_e, label: NEAT + energy, config: ../paper/acrobot_generalization_neat.yaml,
     set: {task.observe_energy: true}}
  - name: sbb0_all_e
    label: SBB 0 all five + energy
    config: ../paper/acrobot_generalization_sbb.yaml
    set: {task.observe_energy: true, algorithm.point_fresh: 0.1, algorithm.point_parent: key,
          algorithm.point_removal: key, algorithm.unique_bids: true, algorithm.prune: true,
          algorithm.points_per_level: true}
  - name: sbb1_all_e
    label: SBB 1 all five + energy
    config: ../paper/acrobot_generalization_hsbb.yaml
    from: sbb0_all_e
    set: {task.observe_energy: true, algorithm.point_fresh: 0.1, algorithm.point_parent: key,
          algorithm.point_removal: key, algorithm.unique_bids: true, algorithm.prune: true,
          algorithm.points_per_level: true}
analysis:
  measures: [test_champion_solved, test_population_mean_solved, test_population_union_solved]
  paired: [[sbb1, sbb0_e], [sbb1, sbb0_all_e], [sbb1, sbb1_all_e], [sbb0, sbb0_e], [sbb0_all, sbb0_all_e],
           [sbb1_all, sbb1_all_e], [sbb0_all_e, sbb1_all_e], [neat, neat_e]]
  paper:
    sbb0: {generalization: 4.92}
    sbb1: {generalization: 7.95}
    neat: {generalization: 1.81}
