# A first standing job, a few minutes on 2 cores: stand for 3 s with little effort, starting
# from the static-optimisation activations (results/stand_static/params.yaml, made by
# `reflexctl static`); the cost falls as CMA-ES tunes the reflex gains so that the horse stays up
# longer (the trunk is set down so the hooves touch the floor). 60 generations of 20: with seed
# 123 it stands the whole 3 s from generation 50 (best 4.66 at generation 60).
name: quickstart
simulation:
  duration: 3.0
  dt: 0.001
  control_dt: 0.005
  initial_state:
    ground_contact: true
controller:
  symmetric: true
  init_file: results/stand_static/params.yaml
  optimize_initial_state: false
measures:
  target_speed: 0.0
  speed_tolerance: 0.1
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.01, effort: 0.0}
optimizer:
  population: 20
  sigma0: 0.5
  max_generations: 60
  seed: 123
output: ../runs
