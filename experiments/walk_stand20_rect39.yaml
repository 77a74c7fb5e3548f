# Issue 6, session 19: NOT the study's controller until the pattern is gone (it starts at 0.225).
# walk_stand10_rect36 (rectified length reflexes) faded 0.29 -> 0.215 on a 10 s horizon at the fade's
# usual 0.00025 a generation, but from 0.225 on its walks live the 10 s and dive after it (s022's own
# start falls at 17.9 s, s0215's at 10.5 s): the horizon is exploited, as rfade24's was at 0.31. So on
# 20 s, from the candidate that made rect36's 0.22 step (results/walk_stand10_rect36_s022/, at 0.225:
# 4 of 7 perturbed starts walk 20 s), its spreads carried. rect36's measures and redrawn starts
# otherwise; fade_below for 4 starts alive 20 s in the band. Seed 3901. Rerun to continue.
name: walk_stand20_rect39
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
  init_file: results/walk_stand10_rect36_s022/best.yaml
  feedforward_scale: 0.225
  init_use: best
  init_std_scale: 1.0
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 0.9     # band 0.75-1.05 m/s, as rect36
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
  seed: 3901
  robust_starts: 4
  robust_redraw: true   # 3 new perturbed starts every generation
  robust_seed: 3901
  robust_speed_sd: 0.025
  robust_angle_sd: 0.01
  robust_velocity_sd: 0.05
  fade_to: 0.0
  fade_step: 0.005
  fade_below: 35.0   # all 4 starts alive 20 s in the band
  diagonal: true   # sep-CMA-ES
output: ../runs
