# Issue 6, session 15: NOT the study's controller until the scale reaches 0. walk_stand10_rfade24
# continued on a 20 s horizon from the candidate that made its 0.305 step (results/walk_stand10_rfade24_s031/,
# at 0.31), because below ~0.35 the 10 s fade kept walks that live the horizon and dive after it:
# that candidate lives 10 s from every start but 20 s from 1 of 8 (falls at 13-19 s, speeding up
# +0.02 m/s per s; tools/robustness.py --starts 8 --duration 20, tools/speed_profile.py). Half-size
# redrawn starts and fade_below 36 as rfade24; ~2x the time a generation. Rerun to continue. Seed 2501.
name: walk_stand20_rfade25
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
  feedforward_harmonics: 2
  init_file: results/walk_stand10_rfade24_s031/best.yaml
  feedforward_scale: 0.31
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
  seed: 2501
  robust_starts: 4
  robust_redraw: true   # 3 new perturbed starts every generation
  robust_seed: 2501
  robust_speed_sd: 0.025   # half the default 0.05 m/s
  robust_angle_sd: 0.01    # half of 0.02 rad
  robust_velocity_sd: 0.05 # half of 0.1 rad/s
  fade_to: 0.0
  fade_step: 0.005
  fade_below: 36.0   # all 4 starts (3 of them new) alive 20 s, mean speed >= ~1.0 m/s
  diagonal: true   # sep-CMA-ES
output: ../runs
