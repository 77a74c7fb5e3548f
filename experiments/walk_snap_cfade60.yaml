# Issue 6, session 26: NOT the study's controller until the pattern is gone. cfade59's template
# (2 of 4 gate) in smaller steps: cfade59's clone 0.075 -> 0.05 lived 3.2 s and its stage walked
# no 10 s in 60 generations; a clone 0.075 -> 0.0625 lives 7.5 s.
# python tools/clone_fade.py walk_snap_cfade60.yaml results/walk_snap_cfade58_s0075/mean_g60.yaml
#   --source-campaign results/walk_snap_cfade58_s0075/campaign.yaml --validated
#   --scales 0.0625 0.05 0.0375 0.025 --start 0 --dagger 0 --ridge 1e-6
name: walk_snap_cfade60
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
  init_file: results/walk_snap_cfade58_s0075/mean_g60.yaml   # replaced by each stage's clone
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
  max_generations: 60   # a stage
  progress_window: 300
  seed: 6001
  robust_starts: 4
  robust_redraw: true
  robust_seed: 6001
  robust_speed_sd: 0.025
  robust_angle_sd: 0.005   # fade52: 0.01; from mid-walk 0.01 rad moves the stance hooves ~1 cm (1 of 4 starts live 20 s)
  robust_velocity_sd: 0.05
  fade_to: 0.0975   # replaced: one fade_step below each stage's scale
  fade_step: 0.0025
  fade_below: 105.0
  fade_count: 1
  fade_validate: 4
  fade_validate_min: 2
  fade_needs_gait: true
  diagonal: true
  evaluate_mean: true
output: ../runs
