# The study's feedback gait: its tölt target of 1.53 m/s +- 0.15, the study's four costs (speed
# band, MCOT, joint-limit torque, effort) and nothing else, 10 s rollouts, pure reflex controller.
# Started from the upright stand (results/stand_upright/best.yaml), pushed off at 1.53 m/s with the
# hooves on the floor. Long run (hours on 2 cores): rerun with --resume ../runs/<run> to continue.
name: tolt_1p5
simulation:
  duration: 10.0
  dt: 0.001
  control_dt: 0.005
  initial_state: {forward_speed: 1.53, ground_contact: true}
controller:
  symmetric: true
  init_file: results/stand_upright/best.yaml
  init_use: best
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
