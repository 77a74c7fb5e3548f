# The README's main job: a few minutes on 2 cores. Stage 1 of the staged practice:
# stand (target speed 0) for 3 s with little effort; the cost falls as the horse stays up
# longer (gait term) and wastes less energy.
name: quickstart
simulation:
  duration: 3.0
  dt: 0.001
  control_dt: 0.005
controller:
  symmetric: true
  optimize_initial_state: false
measures:
  target_speed: 0.0
  speed_tolerance: 0.25
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.01, effort: 1.0}
optimizer:
  population: 16
  max_generations: 40
  seed: 123
output: ../runs
