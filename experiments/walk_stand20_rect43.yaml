# Issue 6, session 21: NOT the study's controller until the pattern is gone (it starts at 0.205).
# walk_stand20_rect42 continued from its CMA-ES mean and spread at generation 25 (results/
# walk_stand20_rect42_g25/mean_g25.yaml, scale 0.205), with the fade gate on the gait rather than
# on a cost: a step needs 2 candidates alive 20 s from all 4 starts at a speed in the band
# (optimizer.fade_needs_gait), fade_below 40 only a ceiling on the shaping terms. Why: walks alive
# from every start cost 34.8 at 0.22, ~36.3 at 0.21 and 37.1-38.3 at 0.205 (stepping, alternation
# and antiphase a little less regular each step), so rect42's fade_below 37 held 0.205 on exactly
# such walks (generation 25: 37.06 and the mean 37.38). The CMA-ES mean is scored every generation
# (optimizer.evaluate_mean). Seed 4301. Rerun to continue.
name: walk_stand20_rect43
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
  init_file: results/walk_stand20_rect42_g25/mean_g25.yaml   # mean + spread at generation 25
  feedforward_scale: 0.205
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
  seed: 4301
  robust_starts: 4
  robust_redraw: true   # 3 new perturbed starts every generation
  robust_seed: 4301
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
