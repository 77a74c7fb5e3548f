# Issue 6, session 16: NOT the study's controller until the scale reaches 0. walk_stand20_rfade27
# with the new optimizer.fade_count 3: rfade27 (fade_below 50, one candidate enough) stepped
# 0.3 -> 0.295 -> 0.29 in generations 1-2 on single survivors (generation 2's median 189: most of
# the population fell at 0.295; its stepping candidate, results/walk_stand20_rfade27_s0295/, walks
# 20 s from 3 of 8 starts), and then nothing lived 20 s at 0.29 for 18 generations while sigma
# grew 1.05 -> 2.27. Here a step needs 3 of the generation's 21 candidates alive 20 s from all 4
# starts at >= ~0.83 m/s. From rfade26's best at 0.3 (results/walk_stand20_rfade26_best/, 20 s from
# 6 of 8 starts). Rerun to continue. Seed 2801.
name: walk_stand20_rfade28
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
  init_file: results/walk_stand20_rfade26_best/best.yaml
  feedforward_scale: 0.3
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
  seed: 2801
  robust_starts: 4
  robust_redraw: true   # 3 new perturbed starts every generation
  robust_seed: 2801
  robust_speed_sd: 0.025   # half the default 0.05 m/s
  robust_angle_sd: 0.01    # half of 0.02 rad
  robust_velocity_sd: 0.05 # half of 0.1 rad/s
  fade_to: 0.0
  fade_step: 0.005
  fade_below: 50.0   # all 4 starts alive 20 s at >= ~0.83 m/s ...
  fade_count: 3      # ... for 3 candidates of the generation, not one lucky survivor
  diagonal: true   # sep-CMA-ES
output: ../runs
