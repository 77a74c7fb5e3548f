# Issue 6, session 14: NOT the study's controller until the scale reaches 0. walk_stand20_cfade17
# (one start, 20 s) with the pattern's coefficients (100) and the antagonistic pathways' gains (192)
# frozen: CMA-ES searches only the monosynaptic C0, KL, KF (75), the initial state (30) and the
# pattern frequency, 106 of 398 parameters, since the fade is a job for the reflexes (session 13:
# the coefficients' RMS moved 0.392 -> 0.410 over the whole fade) and CMA-ES learns several times
# faster in a quarter of the dimensions; the frozen gains stay in the controller as they are. From cfade17's 0.42 step candidate
# (results/walk_stand20_cfade17_s042/: 20 s, "walk", 1.16 m/s), band 1.10-1.40 m/s. Rerun the same
# command to continue. Seed 1801.
name: walk_stand20_cfade18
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
  init_file: results/walk_stand20_cfade17_s042/best.yaml
  feedforward_scale: 0.42
  init_use: best
  free: ["*", "!*.ff.*", "!*-*"]   # pattern coefficients and antagonistic pathways frozen
  init_std_scale: 0.5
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
  max_generations: 800
  target_fitness: 24.0   # counts only at scale 0: alive 20 s at speed (gait term ~0)
  fade_to: 0.0
  fade_step: 0.005
  fade_below: 27.0
  progress_window: 300
  seed: 1801
  robust_starts: 1
  diagonal: true   # sep-CMA-ES
output: ../runs
