# Stage 2 of issue 6: initiate and keep a gait at 1.4 m/s (walk/tolt range) from the
# standing controller, with the initial forward speed and joint offsets optimised.
name: walk
simulation:
  duration: 5.0
  dt: 0.001
  control_dt: 0.005
  initial_state: {forward_speed: 1.4}
controller:
  symmetric: true
  init_file: results/stand/best.yaml
  init_use: best
  init_std_scale: 2.0
  optimize_initial_state: true
measures:
  target_speed: 1.4
  speed_tolerance: 0.2
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.01, effort: 0.0}
optimizer:
  sigma0: 1.0
  max_generations: 3000
  progress_window: 300
  seed: 123
output: ../runs
