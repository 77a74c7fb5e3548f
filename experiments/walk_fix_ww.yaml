# Issue 6, session 4: the push-off walk (walk_step.yaml's set-up) on the model with the
# biceps as a shoulder stay (fascicle-tuned, F0 1.9 -> 10.5 kN). Starts from walk_wide's
# best (made on the old model: the parameter names are the same), planted hooves at rest,
# initial joint velocities optimised, stepping term weighted 50 against gait 100.
name: walk_fix_ww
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
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 50.0}
optimizer:
  sigma0: 1.0
  max_generations: 4000
  progress_window: 300
  seed: 201
  diagonal: true   # sep-CMA-ES
output: ../runs
