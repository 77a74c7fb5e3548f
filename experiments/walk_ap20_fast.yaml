# Issue 6, session 7: walk_ap20's antiphase term (weight 100) from walk_sup_st20_fast's best
# (0.75 m/s, falls at 17.4 s, forelimbs together), in the faster 0.8-1.6 m/s band.
name: walk_ap20_fast
simulation:
  duration: 20.0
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
  init_file: results/walk_sup_st20_fast/best.yaml
  init_use: best
  init_std_scale: 1.0
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 1.2
  speed_tolerance: 0.4
  speed_from: support
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 50.0, alternation: 30.0,
            periodicity: 50.0, antiphase: 100.0}
  min_advance: 0.1
  periodicity_start: 2.0
  antiphase_start: 2.0
  antiphase_signal: position   # what these session-7 runs used (the velocity default came after them)
optimizer:
  sigma0: 1.0
  max_generations: 4000
  progress_window: 300
  seed: 502
  diagonal: true   # sep-CMA-ES
output: ../runs
