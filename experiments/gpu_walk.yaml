# A GPU campaign (execution.backend: warp, docs/gpu.md): the published pure-reflex walk
# (results/walk_track87, the study's controller) continued towards 1.35 m/s, as walk_faster.yaml
# does on 2 cores, but with a population a GPU makes affordable: 512 candidates x 8 starts (the
# nominal one and 7 perturbed, redrawn every generation) = 4096 worlds of 20 s per generation,
# one MuJoCo Warp batch. With lambda = 512 the rank-mu update estimates the full covariance of the
# 297 gains, so the search is not restricted to its diagonal.
#   pip install -e ".[gpu]" && reflexctl optimize experiments/gpu_walk.yaml --report
name: gpu_walk
simulation:
  duration: 20.0
  initial_state:
    state_file: results/walk_track86_start/state.yaml
    ground_contact: false
    stance_at_rest: false
  termination: {min_com_height: 0.85, height_reference: stand}
controller:
  symmetric: true
  init_file: results/walk_track87/best.yaml
  init_use: best
  init_std_scale: 0.5
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 1.35
  speed_tolerance: 0.135
  speed_from: support
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 30.0, alternation: 30.0, antiphase: 30.0}
  min_advance: 0.1
  antiphase_start: 0.5
optimizer:
  population: 512
  sigma0: 1.0
  diagonal: false
  evaluate_mean: true
  max_generations: 100
  seed: 1351
  robust_starts: 8
  robust_redraw: true
  robust_seed: 1351
  robust_speed_sd: 0.0125
  robust_angle_sd: 0.005
  robust_velocity_sd: 0.025
execution:
  backend: warp
  device: cuda:0
output: ../runs
