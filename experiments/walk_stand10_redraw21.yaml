# Issue 6, session 14: NOT the study's controller (reflexes + the pattern at 0.43). Stability
# first: every walk of the fades is a finely tuned transient, not a stable gait (session 14: the
# cfade17 0.42 candidate lives 20 s at scales 0.42, 0.421, 0.425, 0.43 but falls at 0.4195, 0.4205
# and 0.45; a 1e-4 change of its parameters makes it fall at 13.9 s), so no fade step can keep it.
# Here the 3 perturbed starts are drawn anew every generation (`optimizer.robust_redraw`), so a
# candidate cannot be tuned to them; the share of fresh starts that walk measures stability. From
# cfade13's steady 0.43 best (results/walk_stand10_cfade13_s043/), 4 starts, 10 s, all 398
# parameters at 5x the file's spreads, band 1.10-1.40 m/s. Rerun the same command to continue.
# Seed 2101.
name: walk_stand10_redraw21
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
  init_std_scale: 5.0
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
  max_generations: 2000
  progress_window: 300
  seed: 2101
  robust_starts: 4
  robust_redraw: true   # 3 new perturbed starts every generation
  diagonal: true   # sep-CMA-ES
output: ../runs
