# Stage 1 of issue 6: stand for 5 s with minimal effort, reflexes tuned from the
# static-optimisation activations (reflexctl static). Target speed 0 +- 0.1 m/s.
name: stand
simulation:
  duration: 5.0
  dt: 0.001
  control_dt: 0.005
controller:
  symmetric: true
  init_file: ../stand_static/params.yaml
  init_use: mean
  optimize_initial_state: false
measures:
  target_speed: 0.0
  speed_tolerance: 0.1
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.01, effort: 0.0}
optimizer:
  sigma0: 0.5
  max_generations: 300
  progress_window: 100
  seed: 123
output: ../../../runs
