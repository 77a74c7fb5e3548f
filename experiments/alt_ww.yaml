# Issue 6, session 4: the push-off walk of walk_fix_ww.yaml plus the alternation shaping
# term. Every push-off best so far lets left and right limbs of each girdle fall into phase
# within ~0.75 s (rms left-right joint-angle difference 0.57 -> 0.03 rad for walk_fix_ww's
# best) and then sits down; alternation = 1 - mean over girdles of
# min(1, min(time LH alone, time RH alone) / (0.3 x duration)) rewards keeping them apart
# from the first stride on (weight 50; stepping 30). From walk_fix_ww's best.
name: alt_ww
simulation:
  duration: 4.0
  dt: 0.001
  control_dt: 0.005
  initial_state:
    forward_speed: 1.4
    ground_contact: true
    stance_at_rest: true
    joint_offsets: {l_hip: -0.25, l_knee: 0.1, r_hip: 0.05, l_elbow: -0.5, l_wrist: 0.8,
                    r_sct: -0.08, r_shoulder: -0.05}
  termination:
    min_com_height: 0.85
controller:
  symmetric: true
  init_file: results/walk_fix_ww/best.yaml
  init_use: best
  init_std_scale: 2.0
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 1.25
  speed_tolerance: 0.35
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 30.0, alternation: 50.0}
optimizer:
  sigma0: 1.0
  max_generations: 4000
  progress_window: 300
  seed: 241
  diagonal: true   # sep-CMA-ES
output: ../runs
