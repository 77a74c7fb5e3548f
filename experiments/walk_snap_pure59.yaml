# Issue 6, session 26: THE STUDY'S CONTROLLER (constant gains and offsets, rectified length
# reflexes, no pattern), the last stage of the cloned fade: cfade62's settings (20 s from the
# mid-walk state, half-size perturbations) started from the pure clone of the fade's last
# candidate (python tools/clone_reflexes.py CANDIDATE walk_snap_pure59.yaml
# results/walk_snap_pure59_start/clone.yaml --campaign ITS_CAMPAIGN --start 0 --ridge 1e-6).
# Rerun to continue.
name: walk_snap_pure59
simulation:
  duration: 20.0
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
  robust_speed_sd: 0.0125
  robust_angle_sd: 0.0025   # cfade58: 0.005
  robust_velocity_sd: 0.025
  diagonal: true
  evaluate_mean: true
output: ../runs
