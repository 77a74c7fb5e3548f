# Issue 6, session 9 (a last probe): does the trunk rock because the limbs bounce on their joint-limit
# springs? Every controller leans on them (joint_limit ~230-250 N m s/s). walk_pure_robust with the
# joint_limit weight at 1.0 (10 x), from seed 912's best (results/walk_pure_robust_best/), 4 starts,
# 10 s. Seed 916.
name: walk_pure_limits
simulation:
  duration: 10.0
  dt: 0.001
  control_dt: 0.005
  initial_state:
    forward_speed: 1.0
    ground_contact: true
    stance_at_rest: true
    joint_offsets: {l_hip: -0.25, l_knee: 0.1, r_hip: 0.05, l_elbow: -0.5, l_wrist: 0.8,
                    r_sct: -0.08, r_shoulder: -0.05}
  termination:
    min_com_height: 0.85
    height_reference: stand
controller:
  symmetric: true
  init_file: results/walk_pure_robust_best/best.yaml
  init_use: best
  init_std_scale: 1.0
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 0.9
  speed_tolerance: 0.5
  speed_from: support
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 1.0, effort: 0.0, stepping: 50.0, alternation: 30.0,
            antiphase: 150.0, pitch: 400.0}
  min_advance: 0.1
  antiphase_start: 1.0
optimizer:
  sigma0: 1.0
  max_generations: 4000
  progress_window: 300
  seed: 916
  diagonal: true   # sep-CMA-ES
  robust_starts: 4
output: ../runs
