# Issue 6, session 11: the study's pure controller, seeded by cloning the new stand lineage's hybrid
# (results/walk_ff5_stand_k10_best/: reflexes + pattern, NOT the study's controller; 5 s at
# 1.46 m/s, stride 1.77 m, alternating) into constant gains over its 1-5 s, starting from its
# state at 1 s:
#   python ../tools/clone_reflexes.py results/walk_ff5_stand_k10_best walk_clone_stand.yaml \
#     results/walk_clone_stand/seed.yaml --start 1 --end 5 --state results/walk_clone_stand/state.yaml --dagger 4
# Same costs as walk_ff5_stand_k10. Seed 1115.
name: walk_clone_stand
simulation:
  duration: 5.0
  dt: 0.001
  control_dt: 0.005
  initial_state:
    forward_speed: 0.0
    ground_contact: false
    stance_at_rest: false
    state_file: results/walk_clone_stand/state.yaml
  termination:
    min_com_height: 0.85
    height_reference: stand
controller:
  symmetric: true
  init_file: results/walk_clone_stand/seed.yaml
  init_use: best
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 1.4
  speed_tolerance: 0.15
  speed_from: support
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 50.0, alternation: 30.0,
            antiphase: 50.0}
  min_advance: 0.1
  antiphase_start: 1.0
optimizer:
  sigma0: 1.0
  max_generations: 4000
  progress_window: 300
  seed: 1115
  diagonal: true   # sep-CMA-ES
output: ../runs
