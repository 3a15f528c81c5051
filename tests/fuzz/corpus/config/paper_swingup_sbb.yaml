# Doucette, Lichodzijewski & Heywood (GECCO 2012), swing-up experiment, SBB with one level ("SBB 0").
# Every value is the paper's (Tables 1 and 2) or SPEC.md's documented reading of it; 8.4 M evaluations.
experiment:
  name: paper_swingup_sbb
  seed: 1
task:
  name: acrobot_swingup      # p_pf = 0.5: half of all new points are the hanging start
  lc: 0.5                    # docs/design.md §3: Table 1 prints 1.0; the paper's results need 0.5
  dt: 0.05
  substeps: 4                # 5 Hz control
  max_steps: 200             # D_max
  position_tolerance: 0.3
  velocity_tolerance: 0.3
  velocity_rule: any         # Eq. 3 as printed
  duration_reward: faster    # docs/design.md §3 F_d decision
  p_pf: 0.5
algorithm:
  name: sbb
  levels: 1
  generations: 1000          # t_max
  host_population: 120       # H_size
  host_gap: 60               # H_gap
  point_population: 120      # P_size
  point_gap: 20              # P_gap
  max_host_size: 10          # ω
  registers: 8
  max_program_size: 48
  p_md: 0.7
  p_ma: 0.7
  p_mm: 0.2
  p_mn: 0.1
  p_delete: 0.5
  p_add: 0.5
  p_mutate: 1.0
  p_swap: 1.0
