# Issue 6, session 20: NOT the study's controller until the pattern is gone (it starts at 0.215).
# walk_stand20_rect40 continued with a looser fade gate: it stepped 0.22 -> 0.215 at its first
# generation and then, at 0.215, bests alive 20 s from all 4 starts in the 0.70-1.00 m/s band scored
# 35.6-36.2 (generations 14-25), just over fade_below 35: not falls or speed but stepping and
# alternation a little less regular than at 0.22 (their terms +1.6), so the step waited on luck.
# Here fade_below 36.5 with fade_count 2: two candidates of a generation must be that good, so no
# single lucky draw steps the scale. From rect40's CMA-ES mean and spread (results/
# walk_stand20_rect40_g26/mean_g26.yaml). Otherwise rect40's campaign. Seed 4101. Rerun to continue.
name: walk_stand20_rect41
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
  init_file: results/walk_stand20_rect40_g26/mean_g26.yaml   # mean + spread at generation 26
  feedforward_scale: 0.215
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
  seed: 4101
  robust_starts: 4
  robust_redraw: true   # 3 new perturbed starts every generation
  robust_seed: 4101
  robust_speed_sd: 0.025
  robust_angle_sd: 0.01
  robust_velocity_sd: 0.05
  fade_to: 0.0
  fade_step: 0.005
  fade_below: 36.5   # all 4 starts alive 20 s in the band, stepping about as regular as rect40's at 0.215
  fade_count: 2      # two such candidates in one generation
  diagonal: true   # sep-CMA-ES
output: ../runs
