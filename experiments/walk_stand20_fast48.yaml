# Issue 6, session 23: NOT the study's controller until the pattern is gone (it starts at 0.18).
# walk_stand20_fast47 (rect46's fade from its 0.18 mean, speed band 0.95-1.25 m/s) restarted with
# the stride clock free to move: fast47's 12 generations (seed 4701) kept the walk at 0.66 m/s, its
# ff.frequency spread being 0.0032 Hz (the clock fixes the stride frequency, 0.75 Hz). The start file
# (results/walk_stand20_fast48_start/mean.yaml) is rect46's generation-51 mean and spread with the
# ff.frequency spread 0.03 Hz and init.forward_speed 0.05 m/s. Seed 4801. Rerun to continue.
name: walk_stand20_fast48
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
  init_file: results/walk_stand20_fast48_start/mean.yaml   # rect46 g51 mean, wider ff.frequency/init.forward_speed spreads
  feedforward_scale: 0.18
  init_std_scale: 1.0
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 1.10    # band 0.95-1.25 m/s (rect44-46: 0.65-0.95)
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
  seed: 4801
  robust_starts: 4
  robust_redraw: true   # 3 new perturbed starts every generation
  robust_seed: 4801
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
