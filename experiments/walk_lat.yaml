# Stage 2 of issue 6 (second round): gait initiation from a lateral-walk posture.
# The limbs start where a lateral-sequence walk puts them at left-hind touch-down: LH
# protracted, LF in mid-swing (elbow and carpus flexed, hoof off the floor), RH in
# mid-stance, RF early in stance. Beyond walk_alt.yaml:
# the trunk is set down so the lowest hoof touches the floor (ground_contact), a
# slower start (1.0 m/s) and a wider speed band (0.9-1.6 m/s) so that surviving while
# moving is rewarded before the exact speed is, and 4 s rollouts so that a hop that
# falls after 2 s scores clearly worse than any sustained stepping.
name: walk_lat
simulation:
  duration: 4.0
  dt: 0.001
  control_dt: 0.005
  initial_state:
    forward_speed: 1.0
    ground_contact: true
    joint_offsets: {l_hip: -0.25, l_knee: 0.1, r_hip: 0.05, l_elbow: -0.5, l_wrist: 0.8,
                    r_sct: -0.08, r_shoulder: -0.05}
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
  seed: 5
output: ../runs
