# Issue 6, session 10: NOT the study's controller. The 10 s stage of walk_ff5_walk_robust, from
# seed 931's best (results/walk_ff5_walk_robust_best/: robust over its 5 s with the forelimbs
# alternating, falls at 5-6 s when run 10 s); same weights (alternation 150, split 300), 4 starts.
# Seed 932.
name: walk_ff5_walk_robust10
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
  max_generations: 4000
  progress_window: 300
  seed: 932
  diagonal: true   # sep-CMA-ES
  robust_starts: 4
output: ../runs
