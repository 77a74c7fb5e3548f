# Issue 6, session 16: NOT the study's controller until the scale reaches 0. walk_stand20_rfade25
# continued with the step criterion loosened from 36 to 40: rfade25 held 0.305 for 31 generations
# (gens 4-34) with a candidate alive 20 s from all 4 starts in every generation but at 0.95-0.98 m/s
# (bests 38-40 > 36), i.e. blocked by speed, not falls. 40 lets a step be made at >= ~0.945 m/s;
# CMA-ES still ranks faster walks higher, and the speed is to be won back in a hold stage at scale 0.
# From rfade25's best at 0.305 (gen 21, results/walk_stand20_rfade25_best/). Rerun to continue. Seed 2601.
name: walk_stand20_rfade26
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
  init_file: results/walk_stand20_rfade25_best/best.yaml
  feedforward_scale: 0.305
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
  seed: 2601
  robust_starts: 4
  robust_redraw: true   # 3 new perturbed starts every generation
  robust_seed: 2601
  robust_speed_sd: 0.025   # half the default 0.05 m/s
  robust_angle_sd: 0.01    # half of 0.02 rad
  robust_velocity_sd: 0.05 # half of 0.1 rad/s
  fade_to: 0.0
  fade_step: 0.005
  fade_below: 40.0   # all 4 starts alive 20 s, mean speed >= ~0.945 m/s (cost ~ 25 + 91 x (1.10 - v))
  diagonal: true   # sep-CMA-ES
output: ../runs
