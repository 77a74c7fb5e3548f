# Issue 6, session 5: a slow walk straight from the re-made upright stand (results/stand_upright,
# session-5 model), without walk_fix_ww's lurch: a gentle push (0.6 m/s), the walk posture
# offsets of walk_fix_ww, target 0.3-0.9 m/s, the mirrored periodicity term (weight 50; over
# 2-5 s the state must come back to its left-right mirror image after half a stride),
# alternation 30, stepping 50 (steps of at least 0.1 m), fall threshold 85 % of the stand's
# COM height. Every push-off best so far kept both forelimbs planted while the trunk moved
# over them; this asks for less speed and so less momentum to carry the trunk over them.
name: slow_walk_st
simulation:
  duration: 5.0
  dt: 0.001
  control_dt: 0.005
  initial_state:
    forward_speed: 0.6
    ground_contact: true
    stance_at_rest: true
    joint_offsets: {l_hip: -0.25, l_knee: 0.1, r_hip: 0.05, l_elbow: -0.5, l_wrist: 0.8,
                    r_sct: -0.08, r_shoulder: -0.05}
  termination:
    min_com_height: 0.85
    height_reference: stand
controller:
  symmetric: true
  init_file: results/stand_upright/best.yaml
  init_use: best
  init_std_scale: 2.0
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 0.6
  speed_tolerance: 0.3
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 50.0, alternation: 30.0,
            periodicity: 50.0}
  min_advance: 0.1
  periodicity_start: 2.0
optimizer:
  sigma0: 1.0
  max_generations: 4000
  progress_window: 300
  seed: 431
  diagonal: true   # sep-CMA-ES
output: ../runs
