# Issue 6, session 11: NOT the study's controller (reflexes + pattern). The 10 s stage of the new
# stand lineage: walk_ff5_stand_k10's best (results/walk_ff5_stand_k10_best/: from the upright
# stand's reflexes, 167 generations, 5 s at 1.46 m/s, stride 1.77 m at 0.87 Hz, alternation 0,
# pitch RMS 2.5 deg at 1.75 Hz; falls at 6.2 s when run longer), 10 s, scored over 4 starts.
# Seed 1112.
name: walk_stand10_robust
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
  init_file: results/walk_ff5_stand_k10_best/best.yaml
  init_use: best
  init_std_scale: 0.5
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 1.4
  speed_tolerance: 0.15
  speed_from: support
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 50.0, alternation: 30.0,
            antiphase: 50.0}
  min_advance: 0.1
  antiphase_start: 1.0
optimizer:
  sigma0: 1.0
  max_generations: 4000
  progress_window: 300
  seed: 1112
  robust_starts: 4
  diagonal: true   # sep-CMA-ES
output: ../runs
