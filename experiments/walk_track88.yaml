# Issue 6, session 32: THE STUDY'S CONTROLLER, walk_track87's robust gait with MCOT as the main
# cost. walk_track87's generation-76 best (results/walk_track87/best.yaml: 20 s at 1.14 m/s from 4
# redrawn starts, "pace") had the cost of its campaign, where once alive and in the speed band the
# antiphase and joint-limit terms outweighed MCOT 10:1. Here MCOT has weight 2 (~24 of the cost), the
# gait-shaping terms 10, the same 4 redrawn starts.
#   reflexctl optimize walk_track88.yaml            (rerun with --resume ../runs/<run> to continue)
name: walk_track88
simulation:
  duration: 20.0
  dt: 0.001
  control_dt: 0.005
  initial_state:
    state_file: results/walk_track86_start/state.yaml
    forward_speed: 0.0
    pitch: 0.0
    joint_offsets: {}
    ground_contact: false    # the state is the source's own: not set down, not re-planted
    stance_at_rest: false
    joint_velocities: {}
  termination:
    min_com_height: 0.85
    height_reference: stand
controller:
  symmetric: true
  feedforward_harmonics: 0
  init_file: results/walk_track87/best.yaml
  init_std_scale: 0.5        # half the CMA-ES spreads in walk_track87's best.yaml
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 1.25
  speed_tolerance: 0.125
  speed_from: support
  weights: {gait: 100.0, mcot: 2.0, joint_limit: 0.1, effort: 0.0, stepping: 10.0, alternation: 10.0,
            antiphase: 10.0}
  min_advance: 0.1
  antiphase_start: 0.5
optimizer:
  sigma0: 1.0
  max_generations: 400
  progress_window: 400
  seed: 8801
  diagonal: true
  evaluate_mean: true
  robust_starts: 4
  robust_redraw: true
  robust_seed: 8801
  robust_speed_sd: 0.0125
  robust_angle_sd: 0.005
  robust_velocity_sd: 0.025
output: ../runs
