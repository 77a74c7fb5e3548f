# Issue 6, session 14: NOT the study's controller until ff.gain x 0.42 reaches 0. Each candidate
# scored at the least pattern it walks with (`optimizer.gain_search_steps`: ff.gain 1, then 7
# bisection steps on [0.5, 1]; walking = 20 s alive with the speed in the band), the pattern
# priced at 1000 x its mean |excitation| (~0.2 at ff.gain 1). Why: at a fixed scale a candidate
# only walks or falls (every fade best sits on the edge of its walk: a 1.2 % cut kills it within
# 5 s), so CMA-ES sees a cliff; the least walking gain is a graded score of how far the reflexes
# carry the walk. From cfade17's 0.42 step candidate (results/walk_stand20_cfade17_s042/), one
# start, 20 s, the monosynaptic gains, init.* and ff.frequency free (106 parameters) at 5x the
# file's spreads. Rerun the same command to continue. Seed 2001.
name: walk_stand20_ffsearch20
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
  free: ["*", "!*.ff.*", "!*-*", "!ff.gain"]   # monosynaptic gains, init.*, ff.frequency; ff.gain is searched
  init_std_scale: 5.0   # the file's std (~1e-4 on the gains after 6 chained stages at x0.5) x 5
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
            feedforward: 1000.0}
  min_advance: 0.1
  antiphase_start: 1.0
optimizer:
  sigma0: 1.0
  max_generations: 2000
  progress_window: 300
  seed: 2001
  robust_starts: 1
  gain_search_steps: 7   # bisection of ff.gain on [0.5, 1]: to 0.004 (0.0016 of scale)
  gain_search_floor: 0.5
  diagonal: true   # sep-CMA-ES
output: ../runs
