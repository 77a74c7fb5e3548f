# Issue 6, session 16: NOT the study's controller until the scale reaches 0. walk_stand20_rfade28
# with optimizer.fade_margin 0.005 (one step): rfade28 stepped 0.3 -> 0.295 at generation 2 with 3
# candidates alive from all 4 starts, and then at 0.295 its medians were 117-200 (most fall) for 10
# generations. The walks sit on a cliff in the scale: rfade26's best at 0.3 lives 20 s from 7 of 8
# starts at 0.301, 6 at 0.3, 1 at 0.299 and 0 at 0.297 and 0.295 (tools/robustness.py --starts 8
# --duration 20 with the campaign's scale edited). CMA-ES, ranking by speed, finds the fastest walk,
# which is on the edge of the walks; a step pushes it over. Scoring the starts at scale - 0 ..
# 0.005 (session 13's 0.02 margin was too dear) makes the step wait for walks that walk at the next
# scale too. From rfade26's best at 0.3. Rerun to continue. Seed 2901.
name: walk_stand20_rfade29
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
  seed: 2901
  robust_starts: 4
  robust_redraw: true   # 3 new perturbed starts every generation
  robust_seed: 2901
  robust_speed_sd: 0.025   # half the default 0.05 m/s
  robust_angle_sd: 0.01    # half of 0.02 rad
  robust_velocity_sd: 0.05 # half of 0.1 rad/s
  fade_to: 0.0
  fade_step: 0.005
  fade_below: 50.0   # all 4 starts alive 20 s at >= ~0.83 m/s ...
  fade_count: 3      # ... for 3 candidates of the generation, not one lucky survivor
  fade_margin: 0.005 # start k of 4 scored at scale - 0.005 k/3: a step is made by walks that already walk one step lower
  diagonal: true   # sep-CMA-ES
output: ../runs
