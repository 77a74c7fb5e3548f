# Issue 6, session 24: NOT the study's controller until the pattern is gone (it starts at 0.15).
# walk_snap_fade50 went 0.175 -> 0.145 in 93 generations (~25 min on 2 cores) on its 5 s horizon,
# 14x rect47's rate, but below ~0.155 its step candidates lived only 5-6 s when run 20 s (the
# horizon exploited). Its CMA-ES mean at generation 93 (results/walk_snap_fade50_g93/mean_g93.yaml)
# walks 20 s from 4 of 4 starts at 0.16, 3 of 4 at 0.15 and 0 at 0.145. fade51 goes on from that
# mean at 0.15 with the new optimizer.fade_validate_duration: it trains on 5 s but steps only on a
# candidate that walks 20 s from 3 of 4 fresh starts. Otherwise fade50's campaign. Rerun to continue.
name: walk_snap_fade51
simulation:
  duration: 5.0
  dt: 0.001
  control_dt: 0.005
  initial_state:
    state_file: results/walk_snap_pure49_start/state.yaml
    forward_speed: 0.0
  termination:
    min_com_height: 0.85
    height_reference: stand
controller:
  symmetric: true
  length_offset: rectified
  feedforward_harmonics: 2
  init_file: results/walk_snap_fade50_g93/mean_g93.yaml   # mean + spread at generation 93
  feedforward_scale: 0.15
  init_std_scale: 1.0
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 0.60    # band 0.40-0.80 m/s
  speed_tolerance: 0.20
  speed_from: support
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 50.0, alternation: 30.0,
            antiphase: 50.0}
  min_advance: 0.1
  antiphase_start: 0.5
optimizer:
  sigma0: 1.0
  max_generations: 5000
  progress_window: 300
  seed: 5101
  robust_starts: 4
  robust_redraw: true
  robust_seed: 5101
  robust_speed_sd: 0.025
  robust_angle_sd: 0.01
  robust_velocity_sd: 0.05
  fade_to: 0.0
  fade_step: 0.005
  fade_below: 60.0
  fade_count: 1
  fade_validate: 4
  fade_validate_min: 3
  fade_validate_duration: 20.0   # ... each rolled out 20 s, not the 5 s of training
  fade_needs_gait: true
  diagonal: true
  evaluate_mean: true
output: ../runs
