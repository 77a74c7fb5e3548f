# NOT the study's controller: the gait-state option (controller.gait_state), stance/swing
# monosynaptic parameters switched by each limb's ground contact, to reach a stepping gait
# that the pure constant-gain form has not found, and to bootstrap the pure form from its
# state. Otherwise as walk_step.yaml (from walk_wide's best, swing starting = stance,
# planted hooves at rest, initial joint velocities optimised, stepping weight 30).
name: walk_gs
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
  gait_state: true
measures:
  target_speed: 1.25
  speed_tolerance: 0.35
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 30.0}
optimizer:
  sigma0: 1.0
  max_generations: 4000
  progress_window: 400
  seed: 81
  diagonal: true   # sep-CMA-ES
output: ../runs
