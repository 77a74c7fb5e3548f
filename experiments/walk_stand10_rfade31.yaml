# Issue 6, session 17: NOT the study's controller until the scale reaches 0. rfade30 on a 10 s
# horizon again, from its 0.29 step's candidate at 0.295 (results/walk_stand20_rfade30_s029/).
# Why: per hour of 2 cores the 10 s fade of session 15 (rfade24, ~22 s a generation, 0.0003 a
# generation) went ~2.5x as far as the 20 s fades of session 16 (~50 s a generation, rfade30
# 0.3 -> 0.29 in 41), and on a 20 s horizon its candidates came back in 3 generations
# (rfade25). fade_margin and fade_count did not move the edge (session 16), so they are off.
# Check each step on 20 s: tools/robustness.py RUN --starts 8 --duration 20 --draws 0.
# Rerun to continue. Seed 3101.
name: walk_stand10_rfade31
simulation:
  duration: 10.0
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
  init_file: results/walk_stand20_rfade30_s029/best.yaml
  feedforward_scale: 0.295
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
  seed: 3101
  robust_starts: 4
  robust_redraw: true   # 3 new perturbed starts every generation
  robust_seed: 3101
  robust_speed_sd: 0.025   # half the default 0.05 m/s
  robust_angle_sd: 0.01    # half of 0.02 rad
  robust_velocity_sd: 0.05 # half of 0.1 rad/s
  fade_to: 0.0
  fade_step: 0.005
  fade_below: 35.0   # all 4 starts alive 10 s in the band (alive in band ~28 for the start candidate)
  diagonal: true   # sep-CMA-ES
output: ../runs
