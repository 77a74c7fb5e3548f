name: walk_stand20_cfade17
model:
  variant: 17D50M
  reciprocal_apparatus: false
  muscle_strength: 1.0
simulation:
  duration: 20.0
  dt: 0.001
  control_dt: 0.005
  initial_state:
    forward_speed: 1.3
    pitch: 0.0
    joint_offsets:
      l_hip: -0.25
      l_knee: 0.1
      r_hip: 0.05
      l_elbow: -0.5
      l_wrist: 0.8
      r_sct: -0.08
      r_shoulder: -0.05
    ground_contact: true
    stance_at_rest: true
    state_file: null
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
  init_file: ../walk_stand10_cfade13_s043/best.yaml
  init_use: best
  init_std_scale: 0.5
  free:
  - '*'
  optimize_initial_state: true
  optimize_initial_velocities: true
  gait_state: false
  feedforward_harmonics: 2
  feedforward_scale: 0.42
measures:
  target_speed: 1.25
  speed_tolerance: 0.15
  weights:
    gait: 100.0
    mcot: 0.1
    joint_limit: 0.1
    effort: 0.0
    stepping: 50.0
    alternation: 30.0
    antiphase: 50.0
    feedforward: 0.0
  effort_exponent: 2
  slow_twitch: 0.5
  basal_rate: 1.51
  step_rate: 0.8
  min_swing: 0.15
  min_advance: 0.1
  step_needs_support: true
  alternation_fraction: 0.3
  antiphase_start: 1.0
  antiphase_signal: velocity
  antiphase_floor: 0.05
  speed_from: support
optimizer:
  population: null
  diagonal: true
  sigma0: 1.0
  max_generations: 800
  min_progress: 1.0e-05
  progress_window: 300
  target_fitness: 24.0
  flat_fitness_tol: 1.0e-09
  seed: 1701
  robust_starts: 1
  robust_speed_sd: 0.05
  robust_angle_sd: 0.02
  robust_velocity_sd: 0.1
  robust_seed: 0
  fade_to: 0.0
  fade_step: 0.005
  fade_below: 27.0
workers: null
output: ../../../runs
sweep: null
seeds: null
