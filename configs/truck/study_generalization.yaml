# SBB vs hierarchical SBB vs NEAT on the truck's generalization setting, judged on the 100-start grid.
#   NEUROEVO_PLUGIN_PATH=build/plugins build/bin/neuroevo study configs/truck/study_generalization.yaml
name: truck_study_generalization
runs: 10
set:
  experiment.test_every: 50
arms:
  - {name: sbb, label: SBB, config: sbb_uniform.yaml}
  - {name: hsbb, label: SBB 2 levels, config: hsbb_uniform.yaml, from: sbb}
  - {name: neat, label: NEAT, config: neat_uniform.yaml}
analysis:
  measures: [test_champion_solved, test_population_mean_solved, test_population_union_solved]
  paired: [[sbb, hsbb]]      # level 0 of the two-level run of seed s is the one-level run of seed s
