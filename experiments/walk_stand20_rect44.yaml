# Issue 6, session 21: NOT the study's controller until the pattern is gone (it starts at 0.2).
# walk_stand20_rect43 continued from its CMA-ES mean and spread at generation 26 (results/
# walk_stand20_rect43_g26/mean_g26.yaml, scale 0.2) with the speed band lowered again, 0.70-1.00 ->
# 0.65-0.95 m/s (target 0.80): at 0.2 the walks alive 20 s from every start went at 0.686-0.696 m/s
# (generations 16 and 25: 39.5, 38.2 and the mean 39.3), just under the band, so the gait gate
# (fade_needs_gait) held the scale on them. The issue's speed (>= 1.125 m/s) has to come from a
# speed stage once the pattern is gone. Otherwise rect43's campaign. Seed 4401. Rerun to continue.
name: walk_stand20_rect44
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
  init_file: results/walk_stand20_rect43_g26/mean_g26.yaml   # mean + spread at generation 26
  feedforward_scale: 0.2
  init_std_scale: 1.0
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 0.80    # band 0.65-0.95 m/s (rect40-43: 0.70-1.00, rect39: 0.75-1.05)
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
  seed: 4401
  robust_starts: 4
  robust_redraw: true   # 3 new perturbed starts every generation
  robust_seed: 4401
  robust_speed_sd: 0.025
  robust_angle_sd: 0.01
  robust_velocity_sd: 0.05
  fade_to: 0.0
  fade_step: 0.005
  fade_below: 40.0   # a ceiling on the shaping terms; the gait decides (fade_needs_gait)
  fade_count: 2      # two such candidates in one generation
  fade_needs_gait: true   # each alive 20 s from all 4 starts, speed in the band
  diagonal: true   # sep-CMA-ES
  evaluate_mean: true
output: ../runs
