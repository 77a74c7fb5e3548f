# Issue 6, session 11: NOT the study's model (muscle F0 x 2.0). stand_upright's costs, re-tuned
# from its best (results/stand_upright/) on the stronger model, 60 generations: the start of
# walk_sup_st_strong20. stand_upright's own header follows.
# Stand upright for 5 s, target speed 0 +- 0.1 m/s. A fall is declared when the
# COM sinks below 90 % of its start height (an earlier stand campaign used 75 % and its
# best controller sank ~20 % onto the joint limits, a crouch that made stepping hard);
# joint-limit torque costs 0.1 per N m s/s; the trunk starts with the hooves on the floor.
name: stand_strong20
simulation:
  duration: 5.0
  dt: 0.001
  control_dt: 0.005
  initial_state:
    ground_contact: true
  termination:
    min_com_height: 0.9
controller:
  symmetric: true
  init_file: results/stand_upright/best.yaml
  init_use: best
  optimize_initial_state: false
measures:
  target_speed: 0.0
  speed_tolerance: 0.1
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0}
optimizer:
  sigma0: 0.5
  max_generations: 60
  progress_window: 100
  seed: 123
output: ../runs
model:
  muscle_strength: 2.0
