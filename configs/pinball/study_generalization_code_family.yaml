# The SBB code family's mechanisms (docs/decisions.md, "The SBB code family's mechanisms") on the pinball's
# generalization setting, beside the literal arms of study_generalization.yaml: does the hierarchy's gain grow?
# The pinball's offspring points are fresh draws already, so point_fresh and the parent choice change little here;
# removal by key, unique bids, pruning and a point population per level do.
#   NEUROEVO_PLUGIN_PATH=build/plugins build/bin/neuroevo study configs/pinball/study_generalization_code_family.yaml
name: pinball_study_generalization_code_family
runs: 10
set:
  experiment.test_every: 50
arms:
  - {name: sbb, label: SBB, config: sbb_random.yaml}
  - {name: hsbb, label: SBB 2 levels, config: hsbb_random.yaml, from: sbb}
  - {name: neat, label: NEAT, config: neat_random.yaml}
  - name: sbb_cf
    label: SBB code family
    config: sbb_random.yaml
    set: {algorithm.point_fresh: 0.1, algorithm.point_parent: key, algorithm.point_removal: key,
          algorithm.unique_bids: true, algorithm.prune: true, algorithm.points_per_level: true}
  - name: hsbb_cf
    label: SBB 2 levels code family
    config: hsbb_random.yaml
    from: sbb_cf
    set: {algorithm.point_fresh: 0.1, algorithm.point_parent: key, algorithm.point_removal: key,
          algorithm.unique_bids: true, algorithm.prune: true, algorithm.points_per_level: true}
  - name: neat_cf
    label: NEAT code family
    config: neat_random.yaml
    set: {algorithm.point_fresh: 0.1, algorithm.point_parent: key, algorithm.point_removal: key}
analysis:
  measures: [test_champion_solved, test_population_mean_solved, test_population_union_solved]
  paired: [[sbb, hsbb], [sbb_cf, hsbb_cf]]   # level 0 of the two-level run of seed s is the one-level run of seed s
  gains: [[[sbb, hsbb], [sbb_cf, hsbb_cf]]]   # does the second level gain more with the code family? seed by seed
