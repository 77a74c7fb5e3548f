# Issue 6, session 24: NOT the study's controller until the pattern is gone (it starts at 0.175).
# The fade on a short horizon from the walk in progress: rect46's 0.175 walk saved at 5.4 s = 4 clock
# periods with its activations (results/walk_snap_pure49_start/state.yaml), so the pattern clock
# restarts in phase and no start-up is needed; its CMA-ES mean at generation 95 with init.* zeroed
# (results/walk_snap_fade50_start/params.yaml). From that state the walk lives 20 s at 0.174 and
# falls at 4.4 s at 0.1725 (from the designed start: 1.6 s). A 5 s horizon makes a generation ~8x
# cheaper than rect47's 20 s from the designed start; whether the walks it keeps are walks (and
# not transients that last the horizon, as the 10 s fades' were below ~0.35) is what this tests.
# Otherwise rect47's campaign (band 0.40-0.80 m/s, validation on fresh starts). Rerun to continue.
name: walk_snap_fade50
simulation:
  duration: 5.0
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
  init_file: results/walk_snap_fade50_start/params.yaml
  feedforward_scale: 0.175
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
  seed: 5001
  robust_starts: 4
  robust_redraw: true
  robust_seed: 5001
  robust_speed_sd: 0.025
  robust_angle_sd: 0.01
  robust_velocity_sd: 0.05
  fade_to: 0.0
  fade_step: 0.005
  fade_below: 60.0
  fade_count: 1
  fade_validate: 4
  fade_validate_min: 3
  fade_needs_gait: true
  diagonal: true
  evaluate_mean: true
output: ../runs
