# Issue 6, session 13: NOT the study's controller until the scale reaches 0. The continuous fade
# of walk_stand10_cfade.yaml with the walk's speed band lowered to 1.2-1.4 m/s (target 1.3, the
# issue's "walk near 1.25-1.6"): there the fade held 0.44 for 20 generations because the walk
# slows as the pattern fades (best ~28-30 = ~24.6 + the speed penalty at 1.21 m/s under the
# 1.25 m/s edge of the 1.4 +- 0.15 band). From its 0.435 step (results/walk_stand10_cfade_s0435/,
# 1.25 m/s, all 4 starts alive). Rerun the same command to continue. Seed 1302.
name: walk_stand10_cfade13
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
  init_file: results/walk_stand10_cfade_s0435/best.yaml
  feedforward_scale: 0.435
  init_use: best
  init_std_scale: 0.5
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 1.3
  speed_tolerance: 0.1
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
  seed: 1302
  robust_starts: 4
  diagonal: true   # sep-CMA-ES
output: ../runs
