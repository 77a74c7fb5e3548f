# Issue 6, session 25: NOT the study's controller until the pattern is gone (it starts at 0.13).
# fade53 (fade52's campaign from the 0.13 walk's own state) stepped to 0.125 at generation 6 and
# then held it for 50 generations, like fade52 (156). Why the walk falls below 0.13: as the
# pattern fades the hooves skim the floor. The mean swing rise of the lowest hoof sphere (the
# clearance term's measure, mean over 8 s of swings) falls from 7.0 cm at scale 0.15 to 5.3 at
# 0.14, 3.5 at 0.13, 3.1 at 0.1275 and 2.4 at 0.125, where the walk trips at 3.0 s; the hind
# hooves first. fade54 adds the clearance term (weight 30, target 8 cm: shortfall 0.56 at the
# start, +17 to the cost), so the optimiser is asked to lift the hooves by reflexes before the
# fade takes more pattern away. Otherwise fade53's campaign. Rerun to continue.
name: walk_snap_fade54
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
  init_file: results/walk_snap_fade53_start/params.yaml   # fade52's generation-85 mean, init offsets zeroed
  feedforward_scale: 0.13
  init_std_scale: 1.0
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 0.60    # band 0.40-0.80 m/s
  speed_tolerance: 0.20
  speed_from: support
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 50.0, alternation: 30.0,
            antiphase: 50.0, clearance: 30.0}
  clearance_target: 0.08   # m, the lowest hoof sphere's rise in swing that scores 0 (estimated)
  min_advance: 0.1
  antiphase_start: 0.5
optimizer:
  sigma0: 1.0
  max_generations: 5000
  progress_window: 300
  seed: 5401
  robust_starts: 4
  robust_redraw: true
  robust_seed: 5401
  robust_speed_sd: 0.025
  robust_angle_sd: 0.005   # fade52: 0.01; from mid-walk 0.01 rad moves the stance hooves ~1 cm (1 of 4 starts live 20 s)
  robust_velocity_sd: 0.05
  fade_to: 0.0
  fade_step: 0.005
  fade_below: 65.0   # fade53: 60; the clearance term adds ~17 at the start
  fade_count: 1
  fade_validate: 4
  fade_validate_min: 3
  fade_validate_duration: 20.0   # ... each rolled out 20 s, not the 10 s of training
  fade_needs_gait: true
  diagonal: true
  evaluate_mean: true
output: ../runs
