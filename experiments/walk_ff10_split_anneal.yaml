# Issue 6, session 10: walk_ff10_robust_anneal with the `split` term (weight 300): the robust
# hybrid walk (results/walk_ff10_robust_gen11/) faded 0.5 -> 0.25 -> 0.1 -> 0, 20 generations a
# step, 4 starts. In session 9's fade the forelimbs' left-right difference shrank with the pattern
# (11 -> 0 deg) and the antiphase term (a correlation) is flat once they lock; split grades the
# difference on a log scale, so a controller whose lock forms more slowly scores better. Seed 922.
name: walk_ff10_split_anneal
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
  init_file: results/walk_ff10_robust_gen11/best.yaml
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
  max_generations: 20
  progress_window: 300
  seed: 922
  diagonal: true   # sep-CMA-ES
  robust_starts: 4
output: ../runs
sweep:
  field: controller.feedforward_scale
  values: [0.5, 0.25, 0.1, 0.0]
