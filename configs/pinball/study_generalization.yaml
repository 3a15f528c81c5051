# SBB vs hierarchical SBB vs NEAT on pinball's generalization setting.
#   NEUROEVO_PLUGIN_PATH=build/plugins build/bin/neuroevo study configs/pinball/study_generalization.yaml
name: pinball_study_generalization
runs: 20
set:
  experiment.test_every: 50
arms:
  - {name: sbb, label: SBB, config: sbb_random.yaml}
  - {name: hsbb, label: SBB 2 levels, config: hsbb_random.yaml, from: sbb}
  - {name: neat, label: NEAT, config: neat_random.yaml}
analysis:
  measures: [test_champion_solved, test_population_mean_solved, test_population_union_solved]
  paired: [[sbb, hsbb]]     # level 0 of the two-level run of seed s is the one-level run of seed s
