# Issue 6, session 26: THE STUDY'S CONTROLLER (constant gains and offsets, rectified length
# reflexes, no pattern). The last stage of the cloned fade (walk_snap_cfade58.yaml): the last
# stage's validated candidate refitted without its pattern (tools/clone_reflexes.py; thresholds
# kept), optimised from the same mid-walk state. Rerun to continue.
name: walk_snap_pure59
simulation:
  duration: 10.0
  dt: 0.001
  control_dt: 0.005
  initial_state:
    state_file: results/walk_snap_fade53_start/state.yaml
    forward_speed: 0.0
  termination:
    min_com_height: 0.85
    height_reference: stand
controller:
  symmetric: true
  length_offset: rectified
  feedforward_harmonics: 0
  init_file: results/walk_snap_pure59_start/clone.yaml   # written by tools/clone_reflexes.py
  init_std_scale: 1.0
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 0.60    # band 0.40-0.80 m/s
  speed_tolerance: 0.20
  speed_from: support
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 50.0, alternation: 30.0,
            antiphase: 50.0, clearance: 100.0}
  clearance_target: 0.08   # m, the lowest hoof sphere's rise in swing that scores 0 (estimated)
  min_advance: 0.1
  antiphase_start: 0.5
optimizer:
  sigma0: 1.0
  max_generations: 5000
  progress_window: 300
  seed: 5901
  robust_starts: 4
  robust_redraw: true
  robust_seed: 5901
  robust_speed_sd: 0.025
  robust_angle_sd: 0.005   # fade52: 0.01; from mid-walk 0.01 rad moves the stance hooves ~1 cm (1 of 4 starts live 20 s)
  robust_velocity_sd: 0.05
  diagonal: true
  evaluate_mean: true
output: ../runs
