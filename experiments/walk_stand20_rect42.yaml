# Issue 6, session 21: NOT the study's controller until the pattern is gone (it starts at 0.21).
# walk_stand20_rect41 continued from its CMA-ES mean and spread at generation 17 (results/
# walk_stand20_rect41_g17/mean_g17.yaml, scale 0.21), fade_below 36.5 -> 37 (each step has made
# stepping a little less regular, +~0.5), still 2 candidates of a generation. Speed band kept at
# 0.70-1.00 m/s: the walk sits at its floor (0.70) and the issue needs more speed, not less.
# New here: optimizer.evaluate_mean, the CMA-ES mean scored as one candidate of every generation
# (rect41's mean lived 20 s from 5 of 8 starts while the samples' medians were 120-200, and
# rect42's first 3 generations without it had no candidate alive 20 s). Seed 4201. Rerun to continue.
name: walk_stand20_rect42
simulation:
  duration: 20.0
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
  length_offset: rectified
  feedforward_harmonics: 2
  init_file: results/walk_stand20_rect41_g17/mean_g17.yaml   # mean + spread at generation 17
  feedforward_scale: 0.21
  init_std_scale: 1.0
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 0.85    # band 0.70-1.00 m/s (rect39: 0.75-1.05)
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
  seed: 4201
  robust_starts: 4
  robust_redraw: true   # 3 new perturbed starts every generation
  robust_seed: 4201
  robust_speed_sd: 0.025
  robust_angle_sd: 0.01
  robust_velocity_sd: 0.05
  fade_to: 0.0
  fade_step: 0.005
  fade_below: 37.0   # all 4 starts alive 20 s in the band; each step costs ~0.5 in stepping regularity
  fade_count: 2      # two such candidates in one generation
  diagonal: true   # sep-CMA-ES
  evaluate_mean: true
output: ../runs
