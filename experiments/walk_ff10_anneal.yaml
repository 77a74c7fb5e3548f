# Issue 6, session 9: fade the pattern out of the 10 s hybrid walk (walk_ff10 seed 881's best,
# results/walk_ff10_best/best.yaml: both girdles alternate, 0.85 m/s, alive 10 s) on the 10 s
# horizon, in smaller steps near 0 where walk_ff5_anneal's forelimbs locked (scale <= 0.2);
# 50 generations per step, each from the previous best. At scale 0 the controller is the
# study's pure one exactly. Seed 891.
name: walk_ff10_anneal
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
  init_std_scale: 1.0
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 1.4
  speed_tolerance: 0.15
  speed_from: support
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 50.0, alternation: 60.0,
            antiphase: 150.0}
  min_advance: 0.1
  antiphase_start: 1.0
optimizer:
  sigma0: 1.0
  max_generations: 50
  progress_window: 300
  seed: 891
  diagonal: true   # sep-CMA-ES
output: ../runs
sweep:
  field: controller.feedforward_scale
  values: [0.7, 0.5, 0.35, 0.2, 0.1, 0.0]
