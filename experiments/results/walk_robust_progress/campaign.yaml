name: walk_robust
model:
  variant: 17D50M
  reciprocal_apparatus: false
  drop_idle_wraps: true
  muscle_strength: 1.0
simulation:
  duration: 20.0
  dt: 0.001
  control_dt: 0.005
  motor_noise: 0.01
  motor_noise_seed: 0
  initial_state:
    forward_speed: 0.0
    pitch: 0.0
    perturb_speed_scale: 1.0
    perturb_pitch: 0.0
    joint_offsets: {}
    ground_contact: false
    stance_at_rest: false
    state_file: ../walk_track86_start/state.yaml
    joint_velocities: {}
  termination:
    min_com_height: 0.85
    max_pitch: 0.7
    height_reference: stand
controller:
  symmetric: true
  antagonistic: true
  length_offset: none
  delay_overrides: {}
  delay_scale: 1.0
  init_file: ../walk_track87/best.yaml
  init_use: best
  init_spread: file
  init_std_scale: 0.3
  free:
  - '*'
  optimize_initial_state: true
  optimize_initial_velocities: true
  gait_state: false
  feedforward_harmonics: 0
  clone_from: null
  feedforward_scale: 1.0
measures:
  target_speed: 1.25
  speed_tolerance: 0.125
  weights:
    gait: 100.0
    mcot: 0.1
    joint_limit: 0.1
    effort: 0.0
    stepping: 30.0
    alternation: 30.0
    antiphase: 30.0
    feedforward: 0.0
    clearance: 0.0
    tracking: 0.0
  effort_exponent: 2
  slow_twitch: 0.5
  basal_rate: 1.51
  step_rate: 0.8
  min_swing: 0.15
  min_advance: 0.1
  step_needs_support: true
  alternation_fraction: 0.3
  antiphase_start: 0.5
  antiphase_signal: velocity
  antiphase_floor: 0.05
  clearance_target: 0.08
  speed_from: support
  speed_start: 0.0
optimizer:
  population: null
  diagonal: true
  sigma0: 0.5
  max_generations: 300
  min_progress: 1.0e-05
  progress_window: 400
  target_fitness: null
  flat_fitness_tol: 1.0e-09
  seed: 4201
  robust_starts: 6
  robust_speed_sd: 0.06
  robust_angle_sd: 0.02
  robust_velocity_sd: 0.025
  robust_seed: 4201
  robust_redraw: true
  robust_parameter_sd: 0.0
  fade_to: null
  fade_step: 0.005
  fade_below: null
  evaluate_mean: true
workers: null
execution:
  backend: local
  address: null
  actors: null
  task_timeout_s: null
  retries: 2
  device: cuda:0
output: ../../../runs
tracking: null
sweep: null
seeds: null
