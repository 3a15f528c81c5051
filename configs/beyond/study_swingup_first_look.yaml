# A first look beyond the paper on the swing-up (issue 23, docs/results.md "Beyond the paper"): 10 seeds per arm of
# the paper's SBB 0 swing-up beside three changes, and SBB 0 with SBB 1's budget (2000 generations, 16.8 M
# evaluations) under the printed and the strict capture rule. `champion: success_point` only names the champion (the
# populations are the faithful arm's), so any gain would come from a faster host that the mean outcome passed over.
#   neuroevo study configs/beyond/study_swingup_first_look.yaml [--runs N] [--jobs N]
name: study_swingup_first_look
runs: 10
arms:
  - {name: sbb0, label: SBB 0, config: ../paper/acrobot_swingup_sbb.yaml}
  - name: sp
    label: SBB 0 champion success_point
    config: ../paper/acrobot_swingup_sbb.yaml
    set: {algorithm.champion: success_point}
  - name: unique
    label: SBB 0 unique bids + success_point
    config: ../paper/acrobot_swingup_sbb.yaml
    set: {algorithm.champion: success_point, algorithm.unique_bids: true}
  - name: ppf9
    label: SBB 0 p_pf 0.9 + success_point
    config: ../paper/acrobot_swingup_sbb.yaml
    set: {algorithm.champion: success_point, task.p_pf: 0.9}
  - name: sbb0_2000
    label: SBB 0 2000 generations
    config: ../paper/acrobot_swingup_sbb.yaml
    set: {algorithm.generations: 2000}
  - name: sbb0_2000_strict
    label: SBB 0 2000 generations, strict capture
    config: ../paper/acrobot_swingup_sbb.yaml
    set: {algorithm.generations: 2000, task.velocity_rule: all}
analysis:
  measures: [swing_up_steps]
  lower_is_better: [swing_up_steps]
  paired: [[sbb0, sp], [sbb0, unique], [sbb0, ppf9], [sbb0, sbb0_2000]]
  reference: 82
  reference_label: "Boone's A*"
