# Stage 2 of issue 6: gait initiation from the upright standing controller, upright gait:
# a fall is declared at 85 % of the start COM height (at 75 % crouched, limit-propped gaits
# appear) and joint-limit torque costs 0.1 per N m s/s.
# The limbs start where a lateral-sequence walk puts them at left-hind touch-down: LH
# protracted, LF in mid-swing (elbow and carpus flexed, hoof off the floor), RH in
# mid-stance, RF early in stance; the trunk is set down so that the lowest hoof touches
# the floor (ground_contact) and pushed forward at 1.0 m/s (initial speed and joint
# offsets are optimised too). Any forward speed in 0.3-1.6 m/s scores fully: in the gait
# measure standing still scores the same as falling at once, so with a narrow band the
# optimiser is paid only for speed and finds forward dives (earlier walk campaigns);
# here a slow walk that survives beats a fast dive. 4 s rollouts, so that a hop that falls
# after 2 s scores clearly worse than sustained stepping.
name: walk_upright
simulation:
  duration: 4.0
  dt: 0.001
  control_dt: 0.005
  initial_state:
    forward_speed: 1.0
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
  target_speed: 0.95
  speed_tolerance: 0.65
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0}
optimizer:
  sigma0: 1.0
  max_generations: 4000
  progress_window: 400
  seed: 31
output: ../runs
