# Issue 6, session 8: the study's pure controller again, seeded by cloning. walk_ff5_ap seed 814's
# hybrid (reflexes + feedforward, NOT the study's controller; a lateral-sequence walk at 0.75 m/s at
# generation ~130, copied to results/walk_clone814/source_best.yaml) folded into constant gains by
# tools/clone_reflexes.py over its 1-5 s, starting from its state at 1 s:
#   python ../tools/clone_reflexes.py results/walk_clone814/source_best.yaml walk_clone814.yaml \
#     results/walk_clone814/seed.yaml --campaign results/walk_clone814/source_campaign.yaml --start 1 --end 5 \
#     --state results/walk_clone814/state.yaml
# The clone alone falls at 0.8 s (excitation R^2 0.78-0.85 per limb). Same costs as walk_ff5_ap.
name: walk_clone814
simulation:
  duration: 5.0
  dt: 0.001
  control_dt: 0.005
  initial_state:
    forward_speed: 0.0
    ground_contact: false
    stance_at_rest: false
    state_file: results/walk_clone814/state.yaml
  termination:
    min_com_height: 0.85
    height_reference: stand
controller:
  symmetric: true
  init_file: results/walk_clone814/seed.yaml
  init_use: best
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 1.4
  speed_tolerance: 0.15
  speed_from: support
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 50.0, alternation: 60.0,
            antiphase: 150.0}
  min_advance: 0.1
optimizer:
  sigma0: 1.0
  max_generations: 4000
  progress_window: 300
  seed: 831
  diagonal: true   # sep-CMA-ES
output: ../runs
