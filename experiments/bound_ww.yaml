# Issue 6, session 4: every push-off controller so far ends with left and right limbs of a
# girdle in phase (the symmetric controller's synchronous mode attracts), then sits down.
# This campaign accepts that mode for now: symmetric initial state (joint offsets and
# velocities held at the stand posture for both sides, so left and right stay identical),
# pushed at the optimised forward speed, stepping credit without step_needs_support (a
# bound's hind and fore pairs alternate). From walk_fix_ww's best controller.
name: bound_ww
simulation:
  duration: 4.0
  dt: 0.001
  control_dt: 0.005
  initial_state:
    forward_speed: 1.4
    ground_contact: true
    stance_at_rest: true
  termination:
    min_com_height: 0.85
controller:
  symmetric: true
  init_file: results/walk_fix_ww/best.yaml
  init_use: best
  init_std_scale: 2.0
  optimize_initial_state: true
  optimize_initial_velocities: true
  free: ["*", "!init.l_*", "!init.r_*"]
measures:
  target_speed: 1.25
  speed_tolerance: 0.35
  step_needs_support: false
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 50.0}
optimizer:
  sigma0: 1.0
  max_generations: 4000
  progress_window: 300
  seed: 221
  diagonal: true   # sep-CMA-ES
output: ../runs
