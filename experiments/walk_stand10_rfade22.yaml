# Issue 6, session 14: NOT the study's controller until the scale reaches 0. The continuous fade
# (`optimizer.fade_to`) with the perturbed starts drawn anew every generation
# (`optimizer.robust_redraw`): a step needs a candidate that walks from 3 starts it was never
# tuned to. From the CMA-ES mean of walk_stand10_redraw21 at its generation 78
# (results/walk_stand10_redraw21_best/mean.yaml: 20 s from 5 of 8 starts, where cfade13's 0.43
# best manages 4 of 8 and redraw21's own best 1 of 8), at its spreads. 4 starts, 10 s, band 1.10-1.40 m/s. Rerun the same command to continue.
# Seed 2201.
name: walk_stand10_rfade22
simulation:
  duration: 10.0
  dt: 0.001
  control_dt: 0.005
  initial_state:
    forward_speed: 1.3
    ground_contact: true
    stance_at_rest: true
    joint_offsets: {l_hip: -0.25, l_knee: 0.1, r_hip: 0.05, l_elbow: -0.5, l_wrist: 0.8,
                    r_sct: -0.08, r_shoulder: -0.05}
  termination:
    min_com_height: 0.85
    height_reference: stand
controller:
  symmetric: true
  feedforward_harmonics: 2
  init_file: results/walk_stand10_redraw21_best/mean.yaml
  feedforward_scale: 0.43
  init_use: best
  init_std_scale: 1.0
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 1.25
  speed_tolerance: 0.15
  speed_from: support
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 50.0, alternation: 30.0,
            antiphase: 50.0}
  min_advance: 0.1
  antiphase_start: 1.0
optimizer:
  sigma0: 1.0
  max_generations: 2000
  progress_window: 300
  seed: 2201
  robust_starts: 4
  robust_redraw: true   # 3 new perturbed starts every generation
  fade_to: 0.0
  fade_step: 0.005
  fade_below: 27.0   # all 4 starts (3 of them new) alive in the speed band
  diagonal: true   # sep-CMA-ES
output: ../runs
