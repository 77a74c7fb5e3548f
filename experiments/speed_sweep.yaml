# The study's staging: raise the target speed in 0.5 m/s steps, each run continuing from
# the previous one's best; two seeds run independently.
name: speed_sweep
simulation:
  duration: 10.0
  initial_state: {forward_speed: 1.0}
measures:
  speed_tolerance: 0.15
optimizer:
  max_generations: 1000
  progress_window: 300
sweep:
  field: measures.target_speed
  values: [1.0, 1.5, 2.0, 2.5]
seeds: [123, 124]
output: ../runs
