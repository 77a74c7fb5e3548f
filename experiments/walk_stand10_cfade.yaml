# Issue 6, session 13: NOT the study's controller until the scale reaches 0. A continuous fade
# (optimizer.fade_to) from the 0.45 best of walk_stand10_fade_s05 (results/walk_stand10_fade_s045/):
# the plain 0.025 steps restart CMA-ES each step and broke the walk each time (the 0.45 best walks
# at 0.44 and falls at 3.9 s at 0.425; the 0.425 stage was at 56.8 after 62 generations). Here the
# scale falls 0.005 after every generation whose best is at most 27 (all 4 starts alive near the
# target speed; a fall costs >= 40), keeping the CMA-ES state. Rerun the same command to continue.
# Seed 1301.
name: walk_stand10_cfade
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
  init_file: results/walk_stand10_fade_s045/best.yaml
  feedforward_scale: 0.45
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
  max_generations: 800
  target_fitness: 24.0   # counts only at scale 0: all 4 starts alive at speed (gait term ~0)
  fade_to: 0.0
  fade_step: 0.005
  fade_below: 27.0
  progress_window: 300
  seed: 1301
  robust_starts: 4
  diagonal: true   # sep-CMA-ES
output: ../runs
