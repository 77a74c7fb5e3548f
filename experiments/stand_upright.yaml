# Stand upright for 5 s: reflexes tuned from the static-optimisation activations
# (`reflexctl static`, results/stand_static/params.yaml), target speed 0 +- 0.1 m/s. A fall is
# declared when the COM sinks below 90 % of its start height (at 75 % the best controller sank
# ~20 % onto the joint limits, a crouch that made stepping hard); joint-limit torque costs 0.1 per
# N m s/s; the trunk starts with the hooves on the floor. Produced results/stand_upright/, the
# start of every walking campaign here.
name: stand_upright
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
  init_file: results/stand_static/params.yaml
  init_use: mean
  optimize_initial_state: false
measures:
  target_speed: 0.0
  speed_tolerance: 0.1
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0}
optimizer:
  sigma0: 0.5
  max_generations: 400
  progress_window: 100
  seed: 123
output: ../runs
