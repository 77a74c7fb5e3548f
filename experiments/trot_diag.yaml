# Stage 2 of issue 6 (second round, variant): gait initiation from a diagonal (trot) posture.
# Diagonal pairs together: LH and RF protracted at touch-down, RH and LF retracted at the
# end of stance (walk_alt.yaml's posture, a bit wider). Beyond walk_alt.yaml, as walk_lat.yaml:
# the trunk is set down so the lowest hoof touches the floor (ground_contact), a
# slower start (1.0 m/s) and a wider speed band (0.9-1.6 m/s) so that surviving while
# moving is rewarded before the exact speed is, and 4 s rollouts so that a hop that
# falls after 2 s scores clearly worse than any sustained stepping.
name: trot_diag
simulation:
  duration: 4.0
  dt: 0.001
  control_dt: 0.005
  initial_state:
    forward_speed: 1.0
    ground_contact: true
    joint_offsets: {l_hip: -0.25, r_hip: 0.25, l_sct: 0.15, r_sct: -0.15, l_shoulder: 0.1, r_shoulder: -0.1}
controller:
  symmetric: true
  init_file: results/stand/best.yaml
  init_use: best
  init_std_scale: 2.0
  optimize_initial_state: true
measures:
  target_speed: 1.25
  speed_tolerance: 0.35
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.01, effort: 0.0}
optimizer:
  sigma0: 1.0
  max_generations: 4000
  progress_window: 400
  seed: 9
output: ../runs
