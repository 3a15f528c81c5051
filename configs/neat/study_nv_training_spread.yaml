# A research option against the faithful arm (docs/decisions.md, docs/neat.md): does training the non-Markov double
# pole from random starts (task.training_spread, a new start every generation with algorithm.fresh_points) raise the
# winners' generalization? The faithful arm is configs/neat/double_pole_nv.yaml unchanged (NEAT 1.2.1's setup).
#   build/bin/neuroevo study configs/neat/study_nv_training_spread.yaml
name: study_nv_training_spread
runs: 30
arms:
  - {name: faithful, label: NEAT 1.2.1 setup, config: double_pole_nv.yaml}
  - name: spread
    label: random starts (spread 0.5)
    config: double_pole_nv.yaml
    set: {task.training_spread: 0.5, algorithm.fresh_points: true}
analysis:
  measures: [evaluations_to_solve, generalization]
  lower_is_better: [evaluations_to_solve]
  success: solved
  paired: [[faithful, spread]]     # the same seeds; only the training starts differ
  paper:
    faithful: {success: 1.0, evaluations_to_solve: 33184, generalization: 286}
