# Issue 6, session 10: footfalls before speed. The pure robust controller of session 9
# (results/walk_pure_robust_best/: 4 starts alive 10 s at 0.44 m/s, forelimbs locked) with the
# `split` term (weight 300), in its own 0.4-1.4 m/s band, 4 starts, 10 s: can the forelimb lock be
# graded away at the slow speed where the controller is stable? Seed 923.
name: walk_pure_split_slow
simulation:
  duration: 10.0
  dt: 0.001
  control_dt: 0.005
  initial_state:
    forward_speed: 1.0
    ground_contact: true
    stance_at_rest: true
    joint_offsets: {l_hip: -0.25, l_knee: 0.1, r_hip: 0.05, l_elbow: -0.5, l_wrist: 0.8,
                    r_sct: -0.08, r_shoulder: -0.05}
  termination:
    min_com_height: 0.85
    height_reference: stand
controller:
  symmetric: true
  init_file: results/walk_pure_robust_best/best.yaml
  init_use: best
  init_std_scale: 0.5
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 0.9
  speed_tolerance: 0.5
  speed_from: support
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 50.0, alternation: 30.0,
            antiphase: 150.0, pitch: 400.0, split: 300.0}
  min_advance: 0.1
  antiphase_start: 1.0
optimizer:
  sigma0: 1.0
  max_generations: 4000
  progress_window: 300
  seed: 923
  diagonal: true   # sep-CMA-ES
  robust_starts: 4
output: ../runs
