# Issue 6, session 11: NOT the study's controller, NOT the study's model past the first step.
# The hybrid (reflexes + pattern) is the easy problem, and even it never walked faster than
# 0.82 m/s (target 1.25-1.55) while keeping triceps_long at full activation and rocking at
# ~1.4 Hz. Is strength the limit? walk_ff5_walk_robust's set-up (5 s, 4 starts, alternation
# 150, split 300) from its best (results/walk_ff5_walk_robust_best/) on models with muscle F0
# x 1.25, 1.5, 2.0 (model.muscle_strength; 25 generations a step, each from the previous best).
# The control at strength 1 is walk_ff5_walk_robust itself (seed 931: 260.4, 0.8 m/s). Seed 1102.
model:
  muscle_strength: 1.0
name: walk_ff5_strength
simulation:
  duration: 5.0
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
  init_file: results/walk_ff5_walk_robust_best/best.yaml
  init_use: best
  init_std_scale: 0.5
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 1.4
  speed_tolerance: 0.15
  speed_from: support
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 50.0, alternation: 150.0,
            antiphase: 150.0, split: 300.0}
  min_advance: 0.1
  antiphase_start: 1.0
optimizer:
  sigma0: 1.0
  max_generations: 25
  progress_window: 300
  seed: 1102
  diagonal: true   # sep-CMA-ES
  robust_starts: 4
output: ../runs
sweep:
  field: model.muscle_strength
  values: [1.25, 1.5, 2.0]
