# Issue 6, session 17: NOT the study's controller (the pattern is at 0.29). walk_stand10_reset34
# on the issue's 20 s horizon: its walks live 10 s and fall at 11-15 s when run 20 s. From its best
# (results/walk_stand10_reset34_g84/best.yaml, generation 34; falls at 15.1 s). Rerun to continue.
# Seed 3501.
name: walk_stand20_reset35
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
  init_file: results/walk_stand10_reset34_g84/best.yaml
  feedforward_scale: 0.29
  feedforward_reset: 1.0        # each limb's pattern clock restarts at its touchdowns ...
  feedforward_reset_after: 2.0  # ... from 2 s on (the start-up's landings are far from the walk's)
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
  max_generations: 400
  progress_window: 300
  seed: 3501
  robust_starts: 4
  robust_redraw: true   # 3 new perturbed starts every generation
  robust_seed: 3501
  robust_speed_sd: 0.025   # half the default 0.05 m/s
  robust_angle_sd: 0.01    # half of 0.02 rad
  robust_velocity_sd: 0.05 # half of 0.1 rad/s
  diagonal: true   # sep-CMA-ES
output: ../runs
