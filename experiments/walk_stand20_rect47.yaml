# Issue 6, session 24: NOT the study's controller until the pattern is gone (it starts at 0.175).
# walk_stand20_rect46 continued from its CMA-ES mean and spread at generation 95 (results/
# walk_stand20_rect46_g95/mean_g95.yaml, scale 0.175; it walks 20 s from its own start there),
# because rect46's checkpoint did not survive between sessions, with the speed band lowered from
# 0.65-0.95 to 0.40-0.80 m/s: since rect40 every held scale has been held at the band's floor (the
# walks that survive a step are the slower, more braked ones; a cut of the pattern in mid-walk
# makes the walk speed up and dive), so the floor has been part of what blocks each step.
# Otherwise rect46's campaign, new seeds (4901). Rerun to continue.
name: walk_stand20_rect47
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
  init_file: results/walk_stand20_rect46_g95/mean_g95.yaml   # mean + spread at generation 95
  feedforward_scale: 0.175
  init_std_scale: 1.0
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 0.60    # band 0.40-0.80 m/s (rect44-46: 0.65-0.95, rect40-43: 0.70-1.00)
  speed_tolerance: 0.20
  speed_from: support
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 50.0, alternation: 30.0,
            antiphase: 50.0}
  min_advance: 0.1
  antiphase_start: 1.0
optimizer:
  sigma0: 1.0
  max_generations: 2000
  progress_window: 300
  seed: 4901
  robust_starts: 4
  robust_redraw: true   # 3 new perturbed starts every generation
  robust_seed: 4901
  robust_speed_sd: 0.025
  robust_angle_sd: 0.01
  robust_velocity_sd: 0.05
  fade_to: 0.0
  fade_step: 0.005
  fade_below: 40.0   # a ceiling on the shaping terms; the gait decides (fade_needs_gait)
  fade_count: 1      # one such candidate (rect42-44: two)
  fade_validate: 4   # ... that also walks from 3 of 4 fresh perturbed starts
  fade_validate_min: 3
  fade_needs_gait: true   # each alive 20 s from all 4 starts, speed in the band
  diagonal: true   # sep-CMA-ES
  evaluate_mean: true
output: ../runs
