# Issue 6, session 14: NOT the study's controller until the scale reaches 0. walk_stand10_cfade13
# continued from its best at 0.395 (results/walk_stand10_cfade13_s0395/: all 4 starts alive 10 s
# but at 1.10 m/s) with the speed band widened to 1.10-1.40 m/s (target 1.25 +- 0.15): in cfade13
# every held scale was gated by the speed band, not by survival (the walk slows as the pattern
# fades), so the fade waited 15-30 generations per 0.005 step. The issue's final check is
# within 10 % of the target (1.125-1.375 m/s at 1.25). Rerun the same command to continue. Seed 1501.
name: walk_stand10_cfade15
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
  init_file: results/walk_stand10_cfade13_s0395/best.yaml
  feedforward_scale: 0.395
  init_use: best
  init_std_scale: 0.5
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
  max_generations: 800
  target_fitness: 24.0   # counts only at scale 0: all 4 starts alive at speed (gait term ~0)
  fade_to: 0.0
  fade_step: 0.005
  fade_below: 27.0
  progress_window: 300
  seed: 1501
  robust_starts: 4
  diagonal: true   # sep-CMA-ES
output: ../runs
