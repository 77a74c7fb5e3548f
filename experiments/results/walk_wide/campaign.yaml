# Stage 2 of issue 6 (variant of walk_push.yaml): wide exploration. The standing
# controller's spreads (C0 ~0.02, gains ~0.02-0.04) times 2 keep every sample close to a
# standing controller, and the push runs glide on planted hooves like it; stepping needs
# much larger gains (force feedback of ~1 in the extensors in SCONE's gait models), so the
# spreads are scaled by 6 here, with sep-CMA-ES (optimizer.diagonal).
name: walk_wide
simulation:
  duration: 4.0
  dt: 0.001
  control_dt: 0.005
  initial_state:
    forward_speed: 1.4
    ground_contact: true
    joint_offsets: {l_hip: -0.25, l_knee: 0.1, r_hip: 0.05, l_elbow: -0.5, l_wrist: 0.8,
                    r_sct: -0.08, r_shoulder: -0.05}
  termination:
    min_com_height: 0.85
controller:
  symmetric: true
  init_file: ../stand_upright/best.yaml
  init_use: best
  init_std_scale: 6.0
  optimize_initial_state: true
measures:
  target_speed: 1.25
  speed_tolerance: 0.35
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0}
optimizer:
  sigma0: 1.0
  max_generations: 4000
  progress_window: 400
  seed: 43
  diagonal: true   # sep-CMA-ES
output: ../../../runs
