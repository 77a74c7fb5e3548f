# Issue 6, session 18: NOT the study's controller until the pattern is gone (it starts at 0.29).
# Every clocked walk of the fade strides at exactly its pattern's period, and the 0.29 walk lives
# 20 s only on a clock x 0.99-1.001 of its own (tools/entrainment.py): its timing is the clock's, and
# the fade stalls where the clock can no longer carry it. A pure gait has no clock, so a walk that
# lives on clocks a little off its own leans less on the pattern's timing. New
# optimizer.robust_frequency_sd: the 3 redrawn perturbed starts run the pattern at ff.frequency x
# (1 + N(0, 0.5 %)). Otherwise rfade31 (10 s, 4 redrawn starts, fade_below 35) from its 0.285 step's
# candidate at 0.29 (results/walk_stand10_rfade31_s0285/), beside walk_stand10_rect36 (the same
# start and fade with rectified length reflexes instead). Seed 3701.
name: walk_stand10_freq37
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
  init_file: results/walk_stand10_rfade31_s0285/best.yaml
  feedforward_scale: 0.29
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
  seed: 3701
  robust_starts: 4
  robust_redraw: true   # 3 new perturbed starts every generation
  robust_seed: 3701
  robust_speed_sd: 0.025   # half the default 0.05 m/s
  robust_angle_sd: 0.01    # half of 0.02 rad
  robust_velocity_sd: 0.05 # half of 0.1 rad/s
  robust_frequency_sd: 0.005  # each perturbed start on a clock x (1 + N(0, 0.5 %))
  fade_to: 0.0
  fade_step: 0.005
  fade_below: 35.0   # all 4 starts alive 10 s in the band (alive in band ~28 for the start candidate)
  diagonal: true   # sep-CMA-ES
output: ../runs
