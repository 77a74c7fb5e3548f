# Issue 6, session 23: NOT the study's controller (the pattern runs at 0.175). Is the start the
# fragile part of a fade step? rect46's 0.18 step candidate (results/walk_stand20_rect46_s018/, its
# best as the mean) falls at ~1 s from every start at 0.175; here only its 30 init.* parameters
# (start speed, pitch, joint offsets and velocities; controller.free) are searched at 0.175, one
# start, 20 generations (seed 7). Outcome: best 115.8, alive 12.3 s (a "walk", 0.64 m/s): the start
# alone buys ~11 s, not the 20.
name: walk_stand20_reseat_s0175
simulation:
  duration: 20.0
  dt: 0.001
  control_dt: 0.005
  initial_state:
    forward_speed: 1.3
    ground_contact: true
    stance_at_rest: true
    joint_offsets:
      l_hip: -0.25
      l_knee: 0.1
      r_hip: 0.05
      l_elbow: -0.5
      l_wrist: 0.8
      r_sct: -0.08
      r_shoulder: -0.05
  termination:
    min_com_height: 0.85
    height_reference: stand
controller:
  symmetric: true
  length_offset: rectified
  feedforward_harmonics: 2
  init_file: ../walk_stand20_rect46_s018/best.yaml
  feedforward_scale: 0.175
  init_std_scale: 1.0
  optimize_initial_state: true
  optimize_initial_velocities: true
  init_use: best
  free:
  - init.*
measures:
  target_speed: 0.8
  speed_tolerance: 0.15
  speed_from: support
  weights:
    gait: 100.0
    mcot: 0.1
    joint_limit: 0.1
    effort: 0.0
    stepping: 50.0
    alternation: 30.0
    antiphase: 50.0
  min_advance: 0.1
  antiphase_start: 1.0
optimizer:
  sigma0: 1.0
  max_generations: 20
  progress_window: 100
  seed: 7
  robust_starts: 1
  robust_seed: 4601
  robust_speed_sd: 0.025
  robust_angle_sd: 0.01
  robust_velocity_sd: 0.05
  diagonal: true
  evaluate_mean: true
output: ../../../runs
