# Issue 6, session 5: walk_per's best (results/walk_per) with a 10 s horizon. Every 4-5 s best so
# far (walk_per, walk_per_asym, slow_walk_st) leans the trunk forward over planted hooves and
# scores its speed from that glide until it falls at 4-5 s; a 10 s run leaves no glide that long,
# so the horse has to step or stand. Otherwise as walk_per (periodicity 50 mirrored over 2-10 s,
# alternation 30, stepping 50, fall threshold 70 % of the stand's COM height).
name: walk_per10
simulation:
  duration: 10.0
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
  periodicity_min_lag: 0.25
  periodicity_max_lag: 1.0
  periodicity_mirror: true
optimizer:
  sigma0: 1.0
  max_generations: 4000
  progress_window: 300
  seed: 451
  diagonal: true   # sep-CMA-ES
output: ../runs
