# Issue 6, session 10: the last step of session 9's robust fade, in finer steps,
# with the `split` term at weight 1000 (strong: ~90 cost units per decade of left-right
# difference in one girdle).
# From seed 913's scale-0.1 best (results/walk_ff10_robust_anneal_s01/: 4 starts alive 10 s at
# 0.55-0.67 m/s, forelimbs a little apart; at scale 0 directly it falls within 4-5 s), scale
# 0.07 -> 0.045 -> 0.025 -> 0.01 -> 0, 15 generations a step, 4 starts. Seed 924.
name: walk_ff10_split_fine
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
  init_file: results/walk_ff10_robust_anneal_s01/best.yaml
  init_use: best
  init_std_scale: 0.5
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 1.4
  speed_tolerance: 0.15
  speed_from: support
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 50.0, alternation: 60.0,
            antiphase: 150.0, pitch: 400.0, split: 1000.0}
  min_advance: 0.1
  antiphase_start: 1.0
optimizer:
  sigma0: 1.0
  max_generations: 15
  progress_window: 300
  seed: 924
  diagonal: true   # sep-CMA-ES
  robust_starts: 4
output: ../runs
sweep:
  field: controller.feedforward_scale
  values: [0.07, 0.045, 0.025, 0.01, 0.0]
