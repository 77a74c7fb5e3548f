# Issue 6, session 24: THE STUDY'S CONTROLLER (pure reflex, constant gains, no pattern), started in
# mid-walk. The rect46 walk (pattern scale 0.175, 0.65 m/s) saved at 5.4 s = 4 of its clock periods,
# with its muscle activations (results/walk_snap_pure49_start/state.yaml, tools/save_state.py), and
# its reflexes without the pattern (params.yaml; init.* zeroed: they are deltas to the state). Cut to
# scale 0 in mid-walk the walk falls within ~0.8 s; the fade has taken 12 sessions from 1.0 to
# 0.175. Here CMA-ES searches the pure controller directly on a short horizon from the walk in
# progress, so that no gait initiation is needed: does a pure reflex continuation of the walk exist
# near the hybrid's reflexes? Spreads: the rect46 mean's x 10. Rerun to continue.
name: walk_snap_pure49
simulation:
  duration: 3.0
  dt: 0.001
  control_dt: 0.005
  initial_state:
    state_file: results/walk_snap_pure49_start/state.yaml
    forward_speed: 0.0
  termination:
    min_com_height: 0.85
    height_reference: stand
controller:
  symmetric: true
  length_offset: rectified
  init_file: results/walk_snap_pure49_start/params.yaml
  init_std_scale: 10.0
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 0.60    # band 0.40-0.80 m/s
  speed_tolerance: 0.20
  speed_from: support
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 50.0, alternation: 30.0,
            antiphase: 50.0}
  min_advance: 0.1
  antiphase_start: 0.5
optimizer:
  sigma0: 1.0
  max_generations: 3000
  progress_window: 300
  seed: 4902
  robust_starts: 4
  robust_redraw: true
  robust_seed: 4902
  robust_speed_sd: 0.025
  robust_angle_sd: 0.01
  robust_velocity_sd: 0.05
  diagonal: true
  evaluate_mean: true
output: ../runs
