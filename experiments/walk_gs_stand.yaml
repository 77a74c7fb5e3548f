# NOT the study's controller (controller.gait_state). From the upright standing controller
# (stance = results/stand_upright/best.yaml) with a hand-made swing phase: extensors off,
# flexors / protractors driven (tools/swing_seed.py, written to results/walk_gs_seed.yaml;
# command in experiments/README.md); the walk_push posture (not walk_wide's crouched start),
# planted hooves at rest, initial joint velocities optimised, stepping weight 30.
name: walk_gs_stand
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
  init_file: results/walk_gs_seed.yaml
  init_use: mean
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
  seed: 91
  diagonal: true   # sep-CMA-ES
output: ../runs
