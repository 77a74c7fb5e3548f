# Issue 6, session 9: fade the pattern out of the robust hybrid walk. From walk_ff10_robust seed
# 911's best at generation 11 (results/walk_ff10_robust_gen11/best.yaml: all 4 starts alive
# 10 s, left-right joint difference 11-18 deg (session 10: its footfalls are a bound), pitch SD ~8 deg;
# alive 20 s when run longer), controller.feedforward_scale 0.6 -> 0.35 -> 0.2 -> 0.1 -> 0,
# 15 generations a step, each from the previous best, still scored over 4 starts with the pitch
# term. At scale 0 the controller is the study's pure one. Seed 913.
name: walk_ff10_robust_anneal
simulation:
  duration: 10.0
  dt: 0.001
  control_dt: 0.005
  initial_state:
    forward_speed: 1.3
    ground_contact: true
    stance_at_rest: true
    joint_offsets: {l_hip: -0.25, l_knee: 0.1, r_hip: 0.05, l_elbow: -0.5, l_wrist: 0.8,
                    r_sct: -0.08, r_shoulder: -0.05}
  termination:
    min_com_height: 0.85
    height_reference: stand
controller:
  symmetric: true
  feedforward_harmonics: 2
  init_file: results/walk_ff10_robust_gen11/best.yaml
  init_use: best
  init_std_scale: 1.0
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 1.4
  speed_tolerance: 0.15
  speed_from: support
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 50.0, alternation: 60.0,
            antiphase: 150.0, pitch: 400.0}
  min_advance: 0.1
  antiphase_start: 1.0
optimizer:
  sigma0: 1.0
  max_generations: 15
  progress_window: 300
  seed: 913
  diagonal: true   # sep-CMA-ES
  robust_starts: 4
output: ../runs
sweep:
  field: controller.feedforward_scale
  values: [0.6, 0.35, 0.2, 0.1, 0.0]
