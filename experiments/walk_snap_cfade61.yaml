# Issue 6, session 26: NOT the study's controller until the pattern is gone. cfade58's template on a
# 20 s horizon with half-size start perturbations. Why: the 0.1275 walk (fade56's mean) is a stable
# cycle with a small basin (20 s from 4 of 4 starts perturbed at 0.1x of fade56's spreads, 2 of 4 at
# 1x), but the stage means of cfade57-60, trained on 10 s, are not: cfade58's 0.075 mean falls at
# 5-20 s even from 0.1x perturbations. The 10 s horizon (and a 10 s gate) never asks for more.
# python tools/clone_fade.py walk_snap_cfade61.yaml results/walk_snap_cfade57_g35/mean_g35.yaml
#   --source-campaign walk_snap_cfade57.yaml --validated --scales 0.1 0.075 0.05 0.025
#   --start 0 --dagger 0 --ridge 1e-6
name: walk_snap_cfade61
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
  init_file: results/walk_snap_cfade57_g35/mean_g35.yaml   # replaced by each stage's clone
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
  seed: 6101
  robust_starts: 4
  robust_redraw: true
  robust_seed: 6101
  robust_speed_sd: 0.0125
  robust_angle_sd: 0.0025   # cfade58: 0.005
  robust_velocity_sd: 0.025
  fade_to: 0.0975   # replaced: one fade_step below each stage's scale
  fade_step: 0.0025
  fade_below: 105.0
  fade_count: 1
  fade_validate: 4
  fade_validate_min: 3
  fade_needs_gait: true
  diagonal: true
  evaluate_mean: true
output: ../runs
