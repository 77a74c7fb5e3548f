# Stage 2 of issue 6: a restart (IPOP-style) from trot_push's best after it converged
# (631 generations, sigma 0.46, best: 2.5 s at 0.65 m/s): same campaign, the best as the
# new mean and its final spreads x 3 as the new ones.
name: trot_restart
simulation:
  duration: 4.0
  dt: 0.001
  control_dt: 0.005
  initial_state:
    forward_speed: 1.4
    ground_contact: true
    joint_offsets: {l_hip: -0.25, r_hip: 0.25, l_sct: 0.15, r_sct: -0.15, l_shoulder: 0.1, r_shoulder: -0.1}
  termination:
    min_com_height: 0.85
controller:
  symmetric: true
  init_file: ../trot_push/best.yaml
  init_use: best
  init_std_scale: 3.0
  optimize_initial_state: true
measures:
  target_speed: 1.25
  speed_tolerance: 0.35
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0}
optimizer:
  sigma0: 1.0
  max_generations: 4000
  progress_window: 400
  seed: 47
  diagonal: true   # sep-CMA-ES: adapts per-parameter steps in O(n) generations
output: ../../../runs
