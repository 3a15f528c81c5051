# The paper's generalization experiment (§4.4, Figs. 5 and 6): SBB 0, SBB 1 and NEAT trained from uniform starts
# (p_pf = 0), judged on the 181 non-trivial of 200 test starts, 100 runs each.
#   neuroevo study configs/paper/study_generalization.yaml [--runs N] [--jobs N]
# Generalization is read three ways per run (the champion, the mean over the final population, their union); the
# paper's figures (1.81 %, 4.92 %, 7.95 %) are compared with each.
name: study_generalization
runs: 100
set:
  experiment.test_every: 50
arms:
  - {name: sbb0, label: SBB 0, config: acrobot_generalization_sbb.yaml}
  - {name: sbb1, label: SBB 1, config: acrobot_generalization_hsbb.yaml, from: sbb0}
  - {name: neat, label: NEAT, config: acrobot_generalization_neat.yaml}
analysis:
  measures: [test_champion_solved, test_population_mean_solved, test_population_union_solved, swing_up_steps]
  lower_is_better: [swing_up_steps]
  paired: [[sbb0, sbb1]]     # level 0 of SBB 1's run of seed s is SBB 0's run of seed s
  success: solved
  paper:
    sbb0: {generalization: 4.92}
    sbb1: {generalization: 7.95}
    neat: {generalization: 1.81}
