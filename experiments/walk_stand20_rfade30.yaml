# Issue 6, session 16: NOT the study's controller until the scale reaches 0. walk_stand20_rfade29
# with the speed band lowered from 1.10-1.40 to 0.75-1.05 m/s (target 0.9): with fade_margin 0.005
# rfade29 made the 0.295 step at generation 34, and at 0.295 nothing lived 20 s again (medians
# 139-189). Its stepping candidate walks 20 s from 4 of 4 starts with the pattern at 0.3, 0.2983
# and 0.2967 (the scales its starts were scored at) and from 1 of 4 at 0.295, 0 at 0.293
# (tools/robustness.py --feedforward-scale): the lower edge of the walks tracks the lowest scale
# scored. Below the band every m/s is worth 91 of cost (cost 44 = 16.5 speed + 16.8 antiphase +
# 9.7 joint limits + 1.2 MCOT for rfade26's 0.92 m/s best), and a faster walk needs more pattern,
# so CMA-ES picks the fastest walk the scored scales just carry: the edge. In the band the speed
# earns nothing and the ranking is by the other terms; the speed is to be won back at scale 0.
# From rfade29's 0.295 step candidate at 0.3 (results/walk_stand20_rfade29_s0295/). Rerun to
# continue. Seed 3001.
name: walk_stand20_rfade30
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
  init_file: results/walk_stand20_rfade29_s0295/best.yaml
  feedforward_scale: 0.3
  init_use: best
  init_std_scale: 1.0
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 0.9     # band 0.75-1.05 m/s: no reward for speed above 0.75 while fading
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
  seed: 3001
  robust_starts: 4
  robust_redraw: true   # 3 new perturbed starts every generation
  robust_seed: 3001
  robust_speed_sd: 0.025   # half the default 0.05 m/s
  robust_angle_sd: 0.01    # half of 0.02 rad
  robust_velocity_sd: 0.05 # half of 0.1 rad/s
  fade_to: 0.0
  fade_step: 0.005
  fade_below: 35.0   # all 4 starts alive 20 s, in the band (alive in band: ~28 = antiphase + joint limits + MCOT)
  fade_count: 3      # ... for 3 candidates of the generation, not one lucky survivor
  fade_margin: 0.005 # start k of 4 scored at scale - 0.005 k/3: a step is made by walks that already walk one step lower
  diagonal: true   # sep-CMA-ES
output: ../runs
