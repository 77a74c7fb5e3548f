# Issue 6, session 11: NOT the study's controller until scale 0. walk_stand10_fade_fine kept all 4
# starts alive 10 s at 0.8, 0.75 and 0.7 (25 generations each; the 0.7 best is
# results/walk_stand10_fade_s07/, 1.30 m/s, alternating; it falls at 12 s when run 20 s), then the
# 0.65 step did not recover in 25 generations (147.6, falls at ~5 s) and the steps after it
# cascaded. From the 0.7 best in 0.025 steps of 40 generations, 4 starts, 10 s. Rerun the same
# command to continue it. Seed 1118.
name: walk_stand10_fade_s07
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
  init_file: results/walk_stand10_fade_s07/best.yaml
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
  max_generations: 40
  progress_window: 300
  seed: 1118
  robust_starts: 4
  diagonal: true   # sep-CMA-ES
output: ../runs
sweep:
  field: controller.feedforward_scale
  values: [0.675, 0.65, 0.625, 0.6, 0.575, 0.55, 0.525, 0.5, 0.475, 0.45, 0.425, 0.4, 0.375, 0.35, 0.325, 0.3, 0.275, 0.25, 0.225, 0.2, 0.175, 0.15, 0.125, 0.1, 0.075, 0.05, 0.025, 0]
