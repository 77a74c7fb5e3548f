# Issue 6, session 29: prob69's mean at generation 61 trained against twice the parameter noise
# (6e-4). On prob69's trajectory N(0, 3e-4) moves the open-loop excitation by RMS 0.0006, N(0, 1e-3)
# by 0.0039; the clone to 0.05625 misses by 0.0015, between them. prob69 raised the share of
# 3e-4 draws it survives (3 -> 6 of 10) but not its clones' lives (8.2 -> 9.1 s at 0.05625). Seed 7001:
# reflexctl optimize walk_snap_prob70.yaml
name: walk_snap_prob70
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
  init_file: results/walk_snap_prob69/mean_g61.yaml
  feedforward_scale: 0.0625
  init_std_scale: 2.0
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
  seed: 7001
  robust_starts: 4
  robust_redraw: true
  robust_seed: 7001
  robust_speed_sd: 0.0125
  robust_angle_sd: 0.0025
  robust_velocity_sd: 0.025
  robust_parameter_sd: 0.0006
  diagonal: true
  evaluate_mean: true
output: ../runs
