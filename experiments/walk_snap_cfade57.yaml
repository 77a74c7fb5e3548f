# Issue 6, session 26: NOT the study's controller until the pattern is gone. A fade step made as a
# fit: tools/clone_reflexes.py (now for rectified layouts, thresholds kept) refits fade56's mean at
# 0.1275 (results/walk_snap_fade56_g120/mean_g120.yaml) for the pattern at 0.1 (one fit: 9.45 s of
# 10 from the state, where the plain step to 0.125 falls at 3 s); this stage optimises it at 0.1 and
# ends at the first candidate that walks 20 s from 3 of 4 fresh starts at 0.0975 (one look-ahead
# validated fade step; target_fitness is only there to stop the run once that step is made).
name: walk_snap_cfade57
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
  init_file: results/walk_snap_cfade57_start/clone.yaml   # fade56 mean_g120 refitted for 0.1
  feedforward_scale: 0.1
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
  max_generations: 80
  progress_window: 300
  seed: 5701
  robust_starts: 4
  robust_redraw: true
  robust_seed: 5701
  robust_speed_sd: 0.025
  robust_angle_sd: 0.005   # fade52: 0.01; from mid-walk 0.01 rad moves the stance hooves ~1 cm (1 of 4 starts live 20 s)
  robust_velocity_sd: 0.05
  fade_to: 0.0975   # one step
  target_fitness: 1.0e+9   # stop once the step is made
  fade_step: 0.0025
  fade_below: 105.0
  fade_count: 1
  fade_validate: 4
  fade_validate_min: 3
  fade_validate_duration: 20.0   # ... each rolled out 20 s, not the 10 s of training
  fade_validate_ahead: true      # ... at the scale the step leads to
  fade_needs_gait: true
  diagonal: true
  evaluate_mean: true
output: ../runs
