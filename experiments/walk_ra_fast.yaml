# Issue 6, session 6: on the model with the hind reciprocal apparatus, from walk_sup_st_ra's
# best (which survives the 10 s by stopping and standing at 0.13 m/s), a faster band that
# standing cannot score in: 0.9-1.6 m/s, 1.25 m/s push. Otherwise as walk_sup_st_ra (support
# speed, 10 s, periodicity 50, alternation 30, stepping 50). Pure reflex controller.
name: walk_ra_fast
model:
  reciprocal_apparatus: true
simulation:
  duration: 10.0
  dt: 0.001
  control_dt: 0.005
  initial_state:
    forward_speed: 1.25
    ground_contact: true
    stance_at_rest: true
    joint_offsets: {l_hip: -0.25, l_knee: 0.1, r_hip: 0.05, l_elbow: -0.5, l_wrist: 0.8,
                    r_sct: -0.08, r_shoulder: -0.05}
  termination:
    min_com_height: 0.85
    height_reference: stand
controller:
  symmetric: true
  init_file: results/walk_sup_st_ra/best.yaml
  init_use: best
  init_std_scale: 2.0
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 1.25
  speed_tolerance: 0.35
  speed_from: support
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 50.0, alternation: 30.0,
            periodicity: 50.0}
  min_advance: 0.1
  periodicity_start: 2.0
optimizer:
  sigma0: 1.0
  max_generations: 4000
  progress_window: 300
  seed: 492
  diagonal: true   # sep-CMA-ES
output: ../runs
