# Issue 6, session 12: NOT the study's controller until scale 0. The plain fade (as
# walk_stand10_fade_fast) from the 0.5 best that walk_stand10_clone_s05 reached by a cloned step
# (results/walk_stand10_clone_s05_best/); cloned steps below 0.5 stalled with one of the 4 starts
# falling at ~2 s (walk_stand10_clone_fade 0.4: 78.5; walk_stand10_clone_fade_fine 0.45: 65.6).
# 0.025 steps, each ending at target_fitness 24 (60 generations at most); the fade stops at a step
# that does not recover (sweep.stop_unless_target). Rerun the same command to continue. Seed 1205.
name: walk_stand10_fade_s05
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
  init_file: results/walk_stand10_clone_s05_best/best.yaml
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
  max_generations: 60
  target_fitness: 24.0   # a stage ends once its best keeps all 4 starts alive at speed (gait term ~0)
  progress_window: 300
  seed: 1205
  robust_starts: 4
  diagonal: true   # sep-CMA-ES
output: ../runs
sweep:
  field: controller.feedforward_scale
  stop_unless_target: true   # a step that does not recover ends the fade (no cascade)
  values: [0.475, 0.45, 0.425, 0.4, 0.375, 0.35, 0.325, 0.3, 0.275, 0.25, 0.225, 0.2, 0.175, 0.15, 0.125, 0.1, 0.075, 0.05, 0.025, 0]
