# Issue 6, session 11: NOT the study's controller until scale 0. walk_stand10_fade in 0.05 steps:
# seed 1116's 0.85 step recovered in 20 generations (results/walk_stand10_fade_s085/: all 4 starts
# alive 10 s, 1.32 m/s, alternating), its 0.7 step did not (falls at ~3 s after 17 generations).
# From the 0.85 best, controller.feedforward_scale 0.8 -> 0.75 -> ... -> 0, 25 generations a step,
# each from the previous best, 4 starts, 10 s. Seed 1117.
name: walk_stand10_fade_fine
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
  init_file: results/walk_stand10_fade_s085/best.yaml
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
  max_generations: 25
  progress_window: 300
  seed: 1117
  robust_starts: 4
  diagonal: true   # sep-CMA-ES
output: ../runs
sweep:
  field: controller.feedforward_scale
  values: [0.8, 0.75, 0.7, 0.65, 0.6, 0.55, 0.5, 0.45, 0.4, 0.35, 0.3, 0.25, 0.2, 0.15, 0.1, 0.05, 0.0]
