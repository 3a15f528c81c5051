# Which reading of the point population and the SBB mechanics reproduces the paper's generalization figures?
# The literal arms (the paper's text: uniform point removal, a uniformly chosen parent ± 0.05 rad, the points carried
# on to the next level) beside the mechanisms of the SBB code family (Lichodzijewski's SCM, GitHub DanielArndt/scm;
# docs/decisions.md, "the SBB code family"), each alone and all together:
#   fresh      algorithm.point_fresh: 0.1                       10 % of new points are fresh uniform draws
#   key        algorithm.point_parent: key, point_removal: key  SCM's point key picks parents and the points to go
#   per level  algorithm.points_per_level: true                 a fresh point population for level 1
#   unique     algorithm.unique_bids: true                      a new symbiont must bid unlike every other one
#   prune      algorithm.prune: true                            members that never won a bid leave their host
#   neuroevo study configs/paper/study_generalization_code_family.yaml [--runs N] [--jobs N]
# Runs go seed by seed through the arms, so a study stopped part way has the same seeds in every arm.
name: study_generalization_code_family
runs: 30
set:
  experiment.test_every: 50
  experiment.points_every: 10
arms:
  - {name: sbb0, label: SBB 0, config: acrobot_generalization_sbb.yaml}
  - name: sbb0_all
    label: SBB 0 all five
    config: acrobot_generalization_sbb.yaml
    set: {algorithm.point_fresh: 0.1, algorithm.point_parent: key, algorithm.point_removal: key,
          algorithm.unique_bids: true, algorithm.prune: true, algorithm.points_per_level: true}
  - {name: neat, label: NEAT, config: acrobot_generalization_neat.yaml}
  - name: neat_all
    label: NEAT fresh + key
    config: acrobot_generalization_neat.yaml
    set: {algorithm.point_fresh: 0.1, algorithm.point_parent: key, algorithm.point_removal: key}
  - name: sbb1_all
    label: SBB 1 all five
    config: acrobot_generalization_hsbb.yaml
    from: sbb0_all
    set: {algorithm.point_fresh: 0.1, algorithm.point_parent: key, algorithm.point_removal: key,
          algorithm.unique_bids: true, algorithm.prune: true, algorithm.points_per_level: true}
  - {name: sbb1, label: SBB 1, config: acrobot_generalization_hsbb.yaml, from: sbb0}
  - {name: sbb0_fresh, label: SBB 0 fresh, config: acrobot_generalization_sbb.yaml, set: {algorithm.point_fresh: 0.1}}
  - name: sbb0_key
    label: SBB 0 key
    config: acrobot_generalization_sbb.yaml
    set: {algorithm.point_parent: key, algorithm.point_removal: key}
  - {name: sbb0_unique, label: SBB 0 unique, config: acrobot_generalization_sbb.yaml, set: {algorithm.unique_bids: true}}
  - {name: sbb0_prune, label: SBB 0 prune, config: acrobot_generalization_sbb.yaml, set: {algorithm.prune: true}}
  - name: sbb1_fresh
    label: SBB 1 fresh
    config: acrobot_generalization_hsbb.yaml
    from: sbb0_fresh
    set: {algorithm.point_fresh: 0.1}
  - name: sbb1_per_level
    label: SBB 1 per level
    config: acrobot_generalization_hsbb.yaml
    from: sbb0
    set: {algorithm.points_per_level: true}
  - {name: neat_fresh, label: NEAT fresh, config: acrobot_generalization_neat.yaml, set: {algorithm.point_fresh: 0.1}}
  - name: neat_key
    label: NEAT key
    config: acrobot_generalization_neat.yaml
    set: {algorithm.point_parent: key, algorithm.point_removal: key}
analysis:
  measures: [test_champion_solved, test_population_mean_solved, test_population_union_solved]
  paired: [[sbb0, sbb1], [sbb0_all, sbb1_all], [sbb0_fresh, sbb1_fresh], [sbb0, sbb1_per_level]]
  gains: [[[sbb0, sbb1], [sbb0_all, sbb1_all]], [[sbb0, sbb1], [sbb0_fresh, sbb1_fresh]]]   # the second level's gain by setting
  # Each reading of the paper as the arms that run it (a mechanism that NEAT or level 0 does not have leaves that
  # arm literal), set against the paper's figures on the final population's mean host (the report ranks them).
  settings_measure: test_population_mean_solved
  settings:
    literal: [sbb0, sbb1, neat]
    all five: [sbb0_all, sbb1_all, neat_all]
    fresh points: [sbb0_fresh, sbb1_fresh, neat_fresh]
    point key: [sbb0_key, neat_key]
    a point population per level: [sbb0, sbb1_per_level, neat]
    unique bids: [sbb0_unique, neat]
    pruning: [sbb0_prune, neat]
  success: solved
  paper:
    sbb0: {generalization: 4.92}
    sbb0_all: {generalization: 4.92}
    sbb0_fresh: {generalization: 4.92}
    sbb0_key: {generalization: 4.92}
    sbb0_unique: {generalization: 4.92}
    sbb0_prune: {generalization: 4.92}
    sbb1: {generalization: 7.95}
    sbb1_all: {generalization: 7.95}
    sbb1_fresh: {generalization: 7.95}
    sbb1_per_level: {generalization: 7.95}
    neat: {generalization: 1.81}
    neat_all: {generalization: 1.81}
    neat_fresh: {generalization: 1.81}
    neat_key: {generalization: 1.81}
