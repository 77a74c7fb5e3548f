# Issue 6, session 29: walk_snap_prob68 with the search 5 x wider. prob68's CMA-ES explored at the
# mean_g162 file's spreads (median 3e-5 per parameter), 10 x finer than the parameter noise it is
# scored under (3e-4), and its mean's cost did not fall in 35 generations (137 at 1, 128-223 after).
# Seed 6901:
# reflexctl optimize walk_snap_prob69.yaml
name: walk_snap_prob69
simulation:
  duration: 20.0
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
  init_file: results/walk_snap_cfade64_s00625/mean_g162.yaml
  feedforward_scale: 0.0625
  init_std_scale: 5.0   # the file's CMA-ES spreads (median 3e-5) x 5, near the parameter noise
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
  max_generations: 200
  progress_window: 300
  seed: 6901
  robust_starts: 4
  robust_redraw: true
  robust_seed: 6901
  robust_speed_sd: 0.0125
  robust_angle_sd: 0.0025
  robust_velocity_sd: 0.025
  robust_parameter_sd: 0.0003
  diagonal: true
  evaluate_mean: true
output: ../runs
