# Stage 2 of issue 6 (variant of walk_upright.yaml): walk_upright.yaml and trot_upright.yaml
# settled on standing with planted hooves while the trunk glides forward at ~0.3 m/s until
# the limbs are too far behind. Here the horse is pushed off at 1.4 m/s and only 0.9-1.6 m/s
# scores, so gliding over planted hooves cannot last and a step is needed; population 40
# (twice the default) for more exploration. Limbs start in the lateral-walk posture of
# walk_upright.yaml; upright gait as there (fall at 85 % of the start COM height,
# joint-limit weight 0.1), trunk set down on the floor, 4 s rollouts.
name: walk_push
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
  init_file: results/stand_upright/best.yaml
  init_use: best
  init_std_scale: 2.0
  optimize_initial_state: true
measures:
  target_speed: 1.25
  speed_tolerance: 0.35
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0}
optimizer:
  sigma0: 1.0
  max_generations: 4000
  progress_window: 400
  seed: 37
  population: 40   # twice the default: more exploration for the step
output: ../runs
