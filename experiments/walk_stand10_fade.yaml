# Issue 6, session 11: NOT the study's controller until scale 0. Fading the pattern out of the
# robust stand-lineage walk (results/walk_stand10_robust_best/: all 4 starts alive 10 s; run 20 s
# it walks the whole 20 s, classified "walk", 1.49 m/s, stride 1.66 m at 0.92 Hz), scored over 4
# starts on its 10 s horizon, controller.feedforward_scale 0.85 -> 0.7 -> 0.55 -> 0.4 -> 0.25 ->
# 0.1 -> 0, 20 generations a step, each from the previous best (the single-start 5 s fade,
# walk_stand5_fade, fell from 0.7 on). At scale 0 the controller is the study's pure one. Seed 1116.
name: walk_stand10_fade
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
  init_file: results/walk_stand10_robust_best/best.yaml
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
  max_generations: 20
  progress_window: 300
  seed: 1116
  robust_starts: 4
  diagonal: true   # sep-CMA-ES
output: ../runs
sweep:
  field: controller.feedforward_scale
  values: [0.85, 0.7, 0.55, 0.4, 0.25, 0.1, 0.0]
