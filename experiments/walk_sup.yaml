# Issue 6, session 5: walk_per's best (results/walk_per) with the gait measure scoring the
# support's progress (measures.speed_from: support: the mean speed of min(COM travel, mean hoof
# travel)). walk_per's best leans the trunk forward over planted forelimbs: 2.37 m of COM travel
# against much less of the hooves; scored this way its gait term rises 0.53 -> 0.83, so the
# glide no longer pays. Otherwise as walk_per (5 s, periodicity 50 mirrored, alternation 30,
# stepping 50, fall threshold 70 % of the stand's COM height).
name: walk_sup
simulation:
  duration: 5.0
  dt: 0.001
  control_dt: 0.005
  initial_state:
    forward_speed: 1.4
    ground_contact: true
    stance_at_rest: true
    joint_offsets: {l_hip: -0.25, l_knee: 0.1, r_hip: 0.05, l_elbow: -0.5, l_wrist: 0.8,
                    r_sct: -0.08, r_shoulder: -0.05}   # walk_fix_ww's, so s281's start is within bounds
  termination:
    min_com_height: 0.7
    height_reference: stand
controller:
  symmetric: true
  init_file: results/walk_per/best.yaml
  init_use: best
  init_std_scale: 1.0
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 1.25
  speed_tolerance: 0.35
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 50.0, alternation: 30.0,
            periodicity: 50.0}
  periodicity_start: 2.0
  speed_from: support
  periodicity_min_lag: 0.25
  periodicity_max_lag: 1.0
  periodicity_mirror: true
optimizer:
  sigma0: 1.0
  max_generations: 4000
  progress_window: 300
  seed: 461
  diagonal: true   # sep-CMA-ES
output: ../runs
