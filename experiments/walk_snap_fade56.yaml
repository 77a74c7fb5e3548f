# Issue 6, session 25: NOT the study's controller until the pattern is gone (it starts at 0.13).
# fade55 (clearance 100, gate 95, step 0.0025, validate ahead) lowered the clearance shortfall
# 0.55 -> ~0.48 in 130 generations but never met its gate (best 96.3). fade56 continues from its
# mean (results/walk_snap_fade55_g131/) with the gate at 100, so that gate candidates are tried
# at 0.1275 by the look-ahead validation. Otherwise fade55's campaign. Rerun to continue.
name: walk_snap_fade56
simulation:
  duration: 10.0
  dt: 0.001
  control_dt: 0.005
  initial_state:
    state_file: results/walk_snap_fade53_start/state.yaml
    forward_speed: 0.0
  termination:
    min_com_height: 0.85
    height_reference: stand
controller:
  symmetric: true
  length_offset: rectified
  feedforward_harmonics: 2
  init_file: results/walk_snap_fade55_g131/mean_g131.yaml   # fade55's CMA-ES mean and spread at generation 131
  feedforward_scale: 0.13
  init_std_scale: 1.0
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 0.60    # band 0.40-0.80 m/s
  speed_tolerance: 0.20
  speed_from: support
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 50.0, alternation: 30.0,
            antiphase: 50.0, clearance: 100.0}
  clearance_target: 0.08   # m, the lowest hoof sphere's rise in swing that scores 0 (estimated)
  min_advance: 0.1
  antiphase_start: 0.5
optimizer:
  sigma0: 1.0
  max_generations: 5000
  progress_window: 300
  seed: 5601
  robust_starts: 4
  robust_redraw: true
  robust_seed: 5601
  robust_speed_sd: 0.025
  robust_angle_sd: 0.005   # fade52: 0.01; from mid-walk 0.01 rad moves the stance hooves ~1 cm (1 of 4 starts live 20 s)
  robust_velocity_sd: 0.05
  fade_to: 0.0
  fade_step: 0.0025   # fade54: 0.005
  fade_below: 100.0   # fade55: 95, never met (best 96.3 in 130 generations)
  fade_count: 1
  fade_validate: 4
  fade_validate_min: 3
  fade_validate_duration: 20.0   # ... each rolled out 20 s, not the 10 s of training
  fade_validate_ahead: true      # ... at the scale the step leads to
  fade_needs_gait: true
  diagonal: true
  evaluate_mean: true
output: ../runs
