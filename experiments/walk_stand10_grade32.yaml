# Issue 6, session 17: NOT the study's controller (the pattern is at 0.29). Why: the fade
# candidates have no speed regulation. rfade31's 0.285 step candidate at 0.29
# (results/walk_stand10_rfade31_s0285/, 20 s walk on level ground) falls within 3.1-10.4 s on a
# grade of +-0.2 % (10.7 N along a 545 kg horse; downhill it speeds up to ~1 m/s and dives,
# uphill it slows and falls; tools/robustness.py --grade), and 1 % less pattern (0.2875) kills it
# the same way. Here the pattern is held and the three redrawn perturbed starts also walk on
# slopes (new optimizer.robust_grade_sd), so that the walks must regulate their speed; then
# tools/robustness.py --feedforward-scale tells whether that also widens the scales they walk
# at. Rerun to continue. Seed 3201.
name: walk_stand10_grade32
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
  max_generations: 400
  progress_window: 300
  seed: 3201
  robust_starts: 4
  robust_redraw: true   # 3 new perturbed starts every generation
  robust_seed: 3201
  robust_speed_sd: 0.025   # half the default 0.05 m/s
  robust_angle_sd: 0.01    # half of 0.02 rad
  robust_velocity_sd: 0.05 # half of 0.1 rad/s
  robust_grade_sd: 0.001  # the 3 perturbed starts on slopes of N(0, 0.1 %) grade, redrawn every generation
  diagonal: true   # sep-CMA-ES
output: ../runs
