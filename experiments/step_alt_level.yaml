# Issue 6, session 4: step_pure_level.yaml (stepping in place, level trunk, pure controller)
# on the model with the biceps stay, from its re-optimised stand, plus the alternation term
# (weight 100): step_pure_level's best lifted the left limbs and kept them up; alternation
# scores a limb held up like a limb that never lifts, and asks each limb to carry its
# girdle alone 30 % of the time.
name: step_alt_level
simulation:
  duration: 4.0
  dt: 0.001
  control_dt: 0.005
  initial_state:
    forward_speed: 0.0
    ground_contact: true
    joint_offsets: {l_elbow: -0.4, l_wrist: 0.6}
  termination:
    min_com_height: 0.85
    max_pitch: 0.15
controller:
  symmetric: true
  init_file: results/stand_upright/best.yaml
  init_use: best
  init_std_scale: 4.0
  free: ["*", "!init.pitch"]
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 0.5
  speed_tolerance: 0.8
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 100.0, alternation: 100.0}
  min_advance: 0.0
optimizer:
  sigma0: 1.0
  max_generations: 4000
  progress_window: 400
  seed: 251
  diagonal: true   # sep-CMA-ES
output: ../runs
