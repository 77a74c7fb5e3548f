# Issue 6, session 14: NOT the study's controller until ff.gain reaches 0. The pattern lowered by
# CMA-ES itself: `controller.feedforward_gain` adds one parameter, ff.gain, that multiplies the
# whole pattern (here on top of feedforward_scale 0.42), and the feedforward term (mean |pattern|,
# ~0.2 at 0.42) is priced at 200, so a candidate that walks with less pattern costs less. Why: the
# fades' fixed scale puts each best on the edge of its walk (session 14: the 0.42 candidate walks
# 30 s at 0.42 but falls ~5 s after the scale drops to 0.415 in mid-walk; a 1e-6 m/s change of its
# start grows to ~2e-2 rad in 10 s) and every step throws the population over it, where here the
# population straddles the edge and follows it. From cfade17's 0.42 step candidate
# (results/walk_stand20_cfade17_s042/), one start, 20 s, the monosynaptic gains, the initial state,
# ff.frequency and ff.gain free (107 parameters), the search 10x the file's std (a first try at 1x
# held ff.gain at ~1.01 for 22 generations, best 65.2 flat). Rerun the same command to continue.
# Seed 1901.
name: walk_stand20_ffgain19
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
  free: ["*", "!*.ff.*", "!*-*"]   # pattern coefficients and antagonistic pathways frozen; ff.gain free
  init_std_scale: 10.0   # the file's std (~1e-4 on the gains after 6 chained stages at x0.5) x 10
  feedforward_gain: true   # ff.gain x the pattern, found by CMA-ES (start 1, spread 0.02)
  feedforward_gain_std: 0.02
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 1.25
  speed_tolerance: 0.15
  speed_from: support
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 50.0, alternation: 30.0,
            antiphase: 50.0,
            feedforward: 200.0}
  min_advance: 0.1
  antiphase_start: 1.0
optimizer:
  sigma0: 1.0
  max_generations: 2000
  progress_window: 300
  seed: 1901
  robust_starts: 1
  diagonal: true   # sep-CMA-ES
output: ../runs
