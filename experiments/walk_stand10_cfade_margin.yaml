# Issue 6, session 13: NOT the study's controller until the scale reaches 0. The continuous fade
# of walk_stand10_cfade13.yaml (speed band 1.2-1.4 m/s) with a margin: of the 4 starts, start k
# runs the pattern at scale - 0.02 k / 3 (optimizer.fade_margin), so a candidate must also walk
# a little below the current scale. Without it every best sat at the edge of its basin: the 0.435
# step's candidate walks 10 s at 0.435 and falls at 9.5 s at 0.43 and at 8.3 s at 0.425, and
# walk_stand10_cfade13 needed 16+ generations for one 0.005 step. From walk_stand10_cfade13's best
# at 0.43 (results/walk_stand10_cfade13_s043/, 27.6). Rerun the same command to continue. Seed 1303.
name: walk_stand10_cfade_margin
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
  init_file: results/walk_stand10_cfade13_s043/best.yaml
  feedforward_scale: 0.43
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
  fade_margin: 0.02
  progress_window: 300
  seed: 1303
  robust_starts: 4
  diagonal: true   # sep-CMA-ES
output: ../runs
