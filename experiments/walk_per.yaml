# Issue 6, session 5: walk_fix_ww's best (results/walk_fix_ww_s281, a push-off that falls at
# 3.8 s) continued with the periodicity term: from 2 s to the end of a 5 s run the state must
# come back to its left-right mirror image after some lag (half a stride), so falling forward
# at speed no longer scores well and a symmetric limit cycle (walk, trot, tölt) does;
# alternation (weight 30) keeps a bound from passing as one. The fall threshold is measured
# from the stand's COM height (height_reference: stand) so that a crouched start does not
# lower it (s281 starts at 0.83 m, 74 % of the stand's 1.12 m).
name: walk_per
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
  init_file: results/walk_fix_ww_s281/best.yaml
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
  seed: 401
  diagonal: true   # sep-CMA-ES
output: ../runs
