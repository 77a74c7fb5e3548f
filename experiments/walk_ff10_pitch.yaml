# Issue 6, session 9: NOT the study's controller (reflexes + pattern). The 10 s hybrid walk
# (walk_ff10 seed 881's best, results/walk_ff10_best/best.yaml) rocks: trunk pitch SD 6.6 deg,
# peak to peak 25 deg. In every pure controller the trunk's rocking lifts both forelimbs off the
# ground together (pitch swinging -28 to +13 deg, fore and hind girdles in turn: a bound), which
# is how the forelimbs lock in phase within the first stride. So first teach the hybrid to walk
# level (pitch term, RMS trunk pitch from the stand's, weight 400), then fade the pattern out
# (walk_ff10_pitch_anneal). init std x 0.3: at x 1 (seed 902) every sample of 11 generations
# was worse than the start (median 466 against 235). Seed 903.
name: walk_ff10_pitch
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
  init_file: results/walk_ff10_best/best.yaml
  init_use: best
  init_std_scale: 0.3
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 1.4
  speed_tolerance: 0.15
  speed_from: support
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 50.0, alternation: 60.0,
            antiphase: 150.0, pitch: 400.0}
  min_advance: 0.1
  antiphase_start: 1.0
optimizer:
  sigma0: 1.0
  max_generations: 4000
  progress_window: 300
  seed: 903
  diagonal: true   # sep-CMA-ES
output: ../runs
