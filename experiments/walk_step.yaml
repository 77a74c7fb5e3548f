# Stage 2 of issue 6, as walk_rest.yaml (from walk_wide's best, planted hooves at rest,
# initial joint velocities optimised) plus the stepping shaping term: every run so far kept
# its hooves planted and glided, and the gait measure alone gives no credit for a step until
# a gait survives. stepping = 1 - mean over limbs of min(1, steps / (0.8/s x 4 s)), a step
# being a swing of >= 0.15 s landing >= 0.2 m ahead; weight 30 against gait 100.
name: walk_step
simulation:
  duration: 4.0
  dt: 0.001
  control_dt: 0.005
  initial_state:
    forward_speed: 1.4
    ground_contact: true
    stance_at_rest: true
    joint_offsets: {l_hip: -0.25, l_knee: 0.1, r_hip: 0.05, l_elbow: -0.5, l_wrist: 0.8,
                    r_sct: -0.08, r_shoulder: -0.05}
  termination:
    min_com_height: 0.85
controller:
  symmetric: true
  init_file: results/walk_wide/best.yaml
  init_use: best
  init_std_scale: 2.0
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 1.25
  speed_tolerance: 0.35
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 30.0}
optimizer:
  sigma0: 1.0
  max_generations: 4000
  progress_window: 400
  seed: 71
  diagonal: true   # sep-CMA-ES
output: ../runs
