# Issue 6, session 20: NOT the study's controller until the pattern is gone (it starts at 0.22).
# walk_stand20_rect39 continued: from its CMA-ES mean and spread at generation 32 (scale 0.22,
# results/walk_stand20_rect39_g32/mean_g32.yaml), with the speed band lowered by 0.05 m/s for the
# fade: rect39 held 0.22 for 27 generations with bests alive 20 s from all 4 starts at 0.72-0.74 m/s,
# just under its 0.75 floor (the walks slow as the pattern shrinks: 0.80 m/s at 0.25). The issue's
# 1.125 m/s has to be reached at scale 0 anyway, in a speed stage of the pure layout.
# Otherwise rect39's campaign. Seed 4001. Rerun to continue.
name: walk_stand20_rect40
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
  init_file: results/walk_stand20_rect39_g32/mean_g32.yaml   # mean + spread at generation 32
  feedforward_scale: 0.22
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
  seed: 4001
  robust_starts: 4
  robust_redraw: true   # 3 new perturbed starts every generation
  robust_seed: 4001
  robust_speed_sd: 0.025
  robust_angle_sd: 0.01
  robust_velocity_sd: 0.05
  fade_to: 0.0
  fade_step: 0.005
  fade_below: 35.0   # all 4 starts alive 20 s in the band
  diagonal: true   # sep-CMA-ES
output: ../runs
