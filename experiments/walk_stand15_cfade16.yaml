# Issue 6, session 14: NOT the study's controller until the scale reaches 0. The continuous fade
# on a 15 s horizon. Why: below ~0.42 the 10 s fade (walk_stand10_cfade13) rode walks that speed
# up until they dive (its 0.395 best: 1.07 m/s in the first second, 1.32 at 9 s, falls at 10.4 s;
# the 0.405 and 0.4 steps' candidates fall at 10.3 and 12.5 s), each a knife edge in the scale
# (the 0.395 best falls at ~2 s from 2 of its 4 starts at 0.39). Its 0.43 best
# (results/walk_stand10_cfade13_s043/) is the last one at a steady speed (1.25-1.28 m/s from 5 s
# to 20 s) and lives 15 s from all 4 starts (1.19-1.21 m/s): the fade restarts from it with 15 s
# rollouts so that a walk that is not steady falls inside the horizon. Speed band 1.10-1.40 m/s
# (target 1.25 +- 0.15; the issue's final check is within 10 % of the target). Rerun the same
# command to continue. Seed 1601.
name: walk_stand15_cfade16
simulation:
  duration: 15.0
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
  init_file: results/walk_stand10_cfade13_s043/best.yaml
  feedforward_scale: 0.43
  init_use: best
  init_std_scale: 0.5
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 1.25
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
  seed: 1601
  robust_starts: 4
  diagonal: true   # sep-CMA-ES
output: ../runs
