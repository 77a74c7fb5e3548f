# THE STUDY'S CONTROLLER, the published gait (results/walk_track87/): walk_track86's best
# (results/walk_track86/best.yaml: 20 s at 1.16 m/s, "pace") lives the 20 s in only 4 of 10 replays
# with its parameters moved by N(0, 1e-8): a knife edge. Here every candidate is rolled out from 4
# starts (the nominal one and 3 perturbed, redrawn every generation), from that best.
#   reflexctl optimize walk_track87.yaml            (rerun with --resume ../runs/<run> to continue)
name: walk_track87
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
  init_file: results/walk_track86/best.yaml
  init_std_scale: 0.5        # half the CMA-ES spreads in walk_track86's best.yaml
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 1.25
  speed_tolerance: 0.125
  speed_from: support
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 30.0, alternation: 30.0,
            antiphase: 30.0}
  min_advance: 0.1
  antiphase_start: 0.5
optimizer:
  sigma0: 1.0
  max_generations: 400
  progress_window: 400
  seed: 8701
  diagonal: true
  evaluate_mean: true
  robust_starts: 4
  robust_redraw: true
  robust_seed: 8701
  robust_speed_sd: 0.0125
  robust_angle_sd: 0.005
  robust_velocity_sd: 0.025
output: ../runs
