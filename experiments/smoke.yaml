# Finishes in well under a minute on 2 cores: tiny population, short rollouts. Used by tests.
name: smoke
simulation:
  duration: 0.5
  control_dt: 0.005
measures:
  target_speed: 0.0
  speed_tolerance: 0.2
optimizer:
  population: 6
  max_generations: 3
  seed: 1
workers: 1
output: ../runs
