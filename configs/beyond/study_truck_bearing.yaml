# The truck's dock bearing as a fifth observation (task.observe_bearing; docs/decisions.md, "Beyond the paper"),
# alone and with the SBB code family's five mechanisms (the Acrobot's best setting, configs/beyond/
# study_generalization_energy.yaml's sbb1_all_e, with the truck's own observation in place of the Acrobot's energy),
# against the faithful arms of configs/truck/study_generalization.yaml at the same budget: 1 000 generations per
# level, judged on the 100-start test grid, never used for training or selection. The arms sbb and hsbb are that
# study's very runs: copy the rows of docs/data/truck_study/runs.csv (or docs/data/truck_code_family/runs.csv) into
# this study's --out folder and they are not run again.
#   NEUROEVO_PLUGIN_PATH=build/plugins neuroevo study configs/beyond/study_truck_bearing.yaml
name: truck_study_generalization_bearing
runs: 10
set:
  experiment.test_every: 50
arms:
  - {name: sbb, label: SBB, config: ../truck/sbb_uniform.yaml}
  - {name: hsbb, label: SBB 2 levels, config: ../truck/hsbb_uniform.yaml, from: sbb}
  - {name: sbb_b, label: SBB + bearing, config: ../truck/sbb_uniform.yaml, set: {task.observe_bearing: true}}
  - {name: hsbb_b, label: SBB 2 levels + bearing, config: ../truck/hsbb_uniform.yaml, from: sbb_b,
     set: {task.observe_bearing: true}}
  - name: sbb_cf_b
    label: SBB code family + bearing
    config: ../truck/sbb_uniform.yaml
    set: {task.observe_bearing: true, algorithm.point_fresh: 0.1, algorithm.point_parent: key,
          algorithm.point_removal: key, algorithm.unique_bids: true, algorithm.prune: true,
          algorithm.points_per_level: true}
  - name: hsbb_cf_b
    label: SBB 2 levels code family + bearing
    config: ../truck/hsbb_uniform.yaml
    from: sbb_cf_b
    set: {task.observe_bearing: true, algorithm.point_fresh: 0.1, algorithm.point_parent: key,
          algorithm.point_removal: key, algorithm.unique_bids: true, algorithm.prune: true,
          algorithm.points_per_level: true}
analysis:
  measures: [test_champion_solved, test_population_mean_solved, test_population_union_solved]
  paired: [[sbb, sbb_b], [hsbb, hsbb_b], [hsbb, hsbb_cf_b], [sbb_b, hsbb_b], [sbb_cf_b, hsbb_cf_b]]
