# Issue 6, session 24: NOT the study's controller until the pattern is gone (it starts at 0.135).
# walk_snap_fade51 (5 s training, 20 s validation) went 0.15 -> 0.13 in 114 generations, then held
# 0.13 for 67: its 8 gate candidates there all failed the 20 s validation, and its CMA-ES mean
# drifted to walks that last the 5 s horizon (at 0.13: 20 s from its own start, 4-8 s from 3
# perturbed ones). fade52 trains on 10 s instead, from fade51's 0.135 step candidate
# (results/walk_snap_fade51_s0135/: validated on 3 of 4 fresh 20 s starts; 2 of 4 of robustness.py's
# at 0.135, 0 at 0.13). Otherwise fade51's campaign. Rerun to continue.
name: walk_snap_fade52
simulation:
  duration: 10.0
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
  init_file: results/walk_snap_fade51_s0135/best.yaml   # fade51's 0.135 step candidate + its spread
  feedforward_scale: 0.135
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
  seed: 5201
  robust_starts: 4
  robust_redraw: true
  robust_seed: 5201
  robust_speed_sd: 0.025
  robust_angle_sd: 0.01
  robust_velocity_sd: 0.05
  fade_to: 0.0
  fade_step: 0.005
  fade_below: 60.0
  fade_count: 1
  fade_validate: 4
  fade_validate_min: 3
  fade_validate_duration: 20.0   # ... each rolled out 20 s, not the 10 s of training
  fade_needs_gait: true
  diagonal: true
  evaluate_mean: true
output: ../runs
