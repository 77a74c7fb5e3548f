# Issue 6, session 10: the study's pure controller with the `split` term (weight 300), from the
# pure end of session 9's robust fade (results/walk_ff10_robust_anneal_s0/: 4 starts alive 10 s
# at 0.67 m/s, forelimbs locked from 2 s). split grades the girdles' left-right hoof velocity
# difference on a log scale (the lock's difference decays like exp(lambda t)), so it has a slope
# where antiphase (a correlation, r = 1) is flat. 4 starts, 10 s, 1.25-1.55 m/s band (the fade's measures). Seed 921.
name: walk_pure_split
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
  feedforward_harmonics: 2   # kept only so the parameter vector (and the 4 starts) match the
  feedforward_scale: 0.0     # robust fade's; at scale 0 the pattern is off: the study's pure controller
  init_file: results/walk_ff10_robust_anneal_s0/best.yaml
  init_use: best
  init_std_scale: 1.0
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 1.4
  speed_tolerance: 0.15
  speed_from: support
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 50.0, alternation: 60.0,
            antiphase: 150.0, pitch: 400.0, split: 300.0}
  min_advance: 0.1
  antiphase_start: 1.0
optimizer:
  sigma0: 1.0
  max_generations: 4000
  progress_window: 300
  seed: 921
  diagonal: true   # sep-CMA-ES
  robust_starts: 4
output: ../runs
