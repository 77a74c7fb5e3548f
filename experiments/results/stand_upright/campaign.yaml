name: stand_upright
model:
  variant: 17D50M
simulation:
  duration: 5.0
  dt: 0.001
  control_dt: 0.005
  initial_state:
    forward_speed: 0.0
    pitch: 0.0
    joint_offsets: {}
    ground_contact: true
    stance_at_rest: false
    state_file: null
    joint_velocities: {}
  termination:
    min_com_height: 0.9
    max_pitch: 0.7
    height_reference: initial
controller:
  symmetric: true
  antagonistic: true
  length_offset: none
  delay_overrides: {}
  delay_scale: 1.0
  init_file: ../stand_static/params.yaml
  init_use: mean
  init_std_scale: 1.0
  free:
  - '*'
  optimize_initial_state: false
  optimize_initial_velocities: false
  gait_state: false
measures:
  target_speed: 0.0
  speed_tolerance: 0.1
  weights:
    gait: 100.0
    mcot: 0.1
    joint_limit: 0.1
    effort: 0.0
    stepping: 0.0
    alternation: 0.0
  effort_exponent: 2
  slow_twitch: 0.5
  basal_rate: 1.51
  step_rate: 0.8
  min_swing: 0.15
  min_advance: 0.2
  step_needs_support: true
  alternation_fraction: 0.3
optimizer:
  population: null
  diagonal: false
  sigma0: 0.5
  max_generations: 400
  min_progress: 1.0e-05
  progress_window: 100
  target_fitness: null
  flat_fitness_tol: 1.0e-09
  seed: 123
workers: null
output: ../../../runs
sweep: null
seeds: null
