# Issue 6, session 27: consolidation, NOT the study's controller. cfade62's 0.0625 stage (from the
# validated 0.075 candidate) stalled: 73 generations, best 152.8, median ~210. That candidate is
# fragile (its clones to 0.06875 / 0.0625 live 17.7 / 8.7 s from the nominal start but 3-7 s from
# perturbed ones), while cfade61's robust 0.1 walk (20 s from 6 of 6 starts) cloned to 0.0875
# nearly for free. So: optimise the 0.075 walk itself at a fixed scale (no fade) for robustness,
# then clone its CMA-ES mean one step down. reflexctl optimize walk_snap_cfade63.yaml
name: walk_snap_cfade63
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
  feedforward_harmonics: 2
  init_file: results/walk_snap_cfade62_s0075v/best.yaml   # cfade62's validated 0.075 candidate
  feedforward_scale: 0.075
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
  max_generations: 40
  progress_window: 300
  seed: 6301
  robust_starts: 4
  robust_redraw: true
  robust_seed: 6301
  robust_speed_sd: 0.0125
  robust_angle_sd: 0.0025   # cfade58: 0.005
  robust_velocity_sd: 0.025
  diagonal: true
  evaluate_mean: true
output: ../runs
