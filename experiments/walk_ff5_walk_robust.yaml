# Issue 6, session 10: NOT the study's controller. Session 9 made walk_ff10's hybrid robust over
# 4 starts and it became a bound (session 10: classified "bound", the forelimbs ~0.1 s apart);
# session 8's lateral walk (results/walk_ff5_ap_gen278/: 0.81 m/s for 5 s, forelimbs alternating,
# footfalls irregular) is the only alternating gait so far. Here it is scored over 4 starts
# with alternation at 150 (60 before) and split 300, so that robustness is sought without
# sliding into the bound. 5 s, seed 931.
name: walk_ff5_walk_robust
simulation:
  duration: 5.0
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
  init_file: results/walk_ff5_ap_gen278/best.yaml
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
  seed: 931
  diagonal: true   # sep-CMA-ES
  robust_starts: 4
output: ../runs
