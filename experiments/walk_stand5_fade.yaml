# Issue 6, session 11: NOT the study's controller until scale 0. A quick test of whether the new
# stand lineage fades into a pure gait or locks like the walk_sup_st lineage did: walk_ff5_stand_k10's
# best (5 s at 1.46 m/s, alternating), controller.feedforward_scale 0.9 -> 0.8 -> ... -> 0.4 (a first try with 0.6 -> 0.35 -> 0.15 -> 0 fell at 2.9 s at 0.6),
# 40 generations a step, each from the previous best, 5 s, one start. Seed 1114.
name: walk_stand5_fade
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
  init_file: results/walk_ff5_stand_k10_best/best.yaml
  init_use: best
  init_std_scale: 0.5
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 1.4
  speed_tolerance: 0.15
  speed_from: support
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 50.0, alternation: 30.0,
            antiphase: 50.0}
  min_advance: 0.1
  antiphase_start: 1.0
optimizer:
  sigma0: 1.0
  max_generations: 40
  progress_window: 300
  seed: 1114
  diagonal: true   # sep-CMA-ES
output: ../runs
sweep:
  field: controller.feedforward_scale
  values: [0.9, 0.8, 0.7, 0.6, 0.5, 0.4]
