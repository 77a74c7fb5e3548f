# The study's feedback gait: target 1.53 m/s, MCOT as the main cost, 10 s rollouts.
# Long run (hours on 2 cores): start it from a standing/gait-initiation result with
# controller.init_file, and resume with --resume after interruptions.
name: tolt_1p5
simulation:
  duration: 10.0
  dt: 0.001
  control_dt: 0.005
  initial_state: {forward_speed: 1.53}
controller:
  symmetric: true
  optimize_initial_state: true
measures:
  target_speed: 1.53
  speed_tolerance: 0.15
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.01, effort: 0.0}
optimizer:
  max_generations: 3000
  min_progress: 1.0e-5
  progress_window: 500
  seed: 123
output: ../runs
