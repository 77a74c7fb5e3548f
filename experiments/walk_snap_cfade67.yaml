# Issue 6, session 28: cfade65 in half steps (0.00625): its 0.05 stage (clone 8.2 s) had nothing
# alive 20 s in 100 generations, the clone to 0.05625 lives 13.6 s (the 0.0625 stage's clone lived
# 12.0 s and had its first 20 s candidate at generation 71), seed 6701:
# python ../tools/clone_fade.py walk_snap_cfade67.yaml results/walk_snap_cfade64_s00625/best.yaml
#   --source-campaign results/walk_snap_cfade64_s00625/campaign.yaml --validated
#   --scales 0.05625 0.05 0.04375 0.0375 0.03125 0.025 --start 0 --dagger 0 --ridge 1e-6 --generations 300
name: walk_snap_cfade67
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
  init_file: results/walk_snap_cfade64_s00625/best.yaml   # replaced by each stage's clone
  feedforward_scale: 0.0625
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
  seed: 6701
  robust_starts: 4
  robust_redraw: true
  robust_seed: 6701
  robust_speed_sd: 0.0125
  robust_angle_sd: 0.0025   # cfade58: 0.005
  robust_velocity_sd: 0.025
  fade_to: 0.06   # replaced: one fade_step below each stage's scale
  fade_step: 0.0025
  fade_below: 105.0
  fade_count: 1
  fade_validate: 4
  fade_validate_min: 3
  fade_needs_gait: true
  diagonal: true
  evaluate_mean: true
output: ../runs
