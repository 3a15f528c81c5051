# Islands of NEAT on the swing-up, and islands trained on the hanging start alone (docs/results.md "Beyond the
# paper"). NEAT's paper run is 934 generations of 150 genomes × 120 points (16.8 M evaluations, SBB 1's budget);
# 8 islands × 116 generations = 928 generations stay within it (16.7 M). The run's champion is the island champion
# with the fastest swing-up from the hanging start (island_champion: success_point, a training point). task.p_pf: 1.0
# makes every training point the hanging start, so each genome or host is judged on the swing-up alone. The SBB arms
# are 16 islands × 125 generations of SBB 0 (16.8 M); islands16 is configs/beyond/study_swingup_islands.yaml's very
# arm: copy the rows of docs/data/beyond_swingup_islands/runs.csv into this study's --out folder and it is not run
# again.
#   neuroevo study configs/beyond/study_swingup_neat_islands.yaml [--runs N] [--jobs N]
name: study_swingup_neat_islands
runs: 30
arms:
  - {name: neat, label: NEAT, config: ../paper/acrobot_swingup_neat.yaml}
  - name: neat_islands8
    label: NEAT, 8 islands × 116 generations
    config: ../paper/acrobot_swingup_neat.yaml
    set: {experiment.islands: 8, experiment.island_champion: success_point, algorithm.generations: 116}
  - name: neat_islands8_hanging
    label: NEAT, 8 islands × 116 generations, hanging start only
    config: ../paper/acrobot_swingup_neat.yaml
    set: {experiment.islands: 8, experiment.island_champion: success_point, algorithm.generations: 116,
          task.p_pf: 1.0}
  - name: islands16
    label: SBB 0, 16 islands × 125 generations
    config: ../paper/acrobot_swingup_sbb.yaml
    set: {experiment.islands: 16, experiment.island_champion: success_point, algorithm.generations: 125}
  - name: islands16_hanging
    label: SBB 0, 16 islands × 125 generations, hanging start only
    config: ../paper/acrobot_swingup_sbb.yaml
    set: {experiment.islands: 16, experiment.island_champion: success_point, algorithm.generations: 125,
          task.p_pf: 1.0}
analysis:
  measures: [swing_up_steps]
  lower_is_better: [swing_up_steps]
  paired: [[neat, neat_islands8_hanging], [neat_islands8, neat_islands8_hanging], [islands16, islands16_hanging]]
  success: solved
  reference: 82
  reference_label: "Boone's A*"
