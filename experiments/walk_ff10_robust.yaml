# Issue 6, session 9: NOT the study's controller (reflexes + pattern). Every best so far
# survives by luck: perturbing all parameters of walk_ff10's best by 1e-4 (or 1e-3) makes it
# fall at 3.5-7.7 s of 10 (7 of 7 draws), and walk_sup_st20's and walk_ap20_asym's 20 s bests
# fall in 5 of 7 and 4 of 5 draws at 1e-3: CMA-ES keeps the lucky outlier, not a stable gait.
# So each candidate is scored over 4 starts (optimizer.robust_starts: its own and 3 perturbed
# ones, speed +-0.05 m/s, angles +-0.02 rad, velocities +-0.1 rad/s), with the pitch term
# (weight 400) so the trunk stops rocking, from results/walk_ff10_best/best.yaml. Seed 911.
name: walk_ff10_robust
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
  init_file: results/walk_ff10_best/best.yaml
  init_use: best
  init_std_scale: 20.0   # the file's std is 0.0055 of the layout's (converged): x 20 gives ~0.1
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 1.4
  speed_tolerance: 0.15
  speed_from: support
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 50.0, alternation: 60.0,
            antiphase: 150.0, pitch: 400.0}
  min_advance: 0.1
  antiphase_start: 1.0
optimizer:
  sigma0: 1.0
  max_generations: 4000
  progress_window: 300
  seed: 911
  diagonal: true   # sep-CMA-ES
  robust_starts: 4
output: ../runs
