# Issue 6, session 8: walk_clone814 continued with left and right gains of their own
# (controller.symmetric: false), from seed 831's best at generation 180 (lives 3.5 s of 5; its
# forelimbs alternate for the first 2 s, then lock in phase, which shared gains cannot grade out
# of): results/walk_clone814/pure831_gen180_asym.yaml, written by
#   python ../tools/split_sides.py results/walk_clone814/pure831_gen180.yaml walk_clone814.yaml \
#     results/walk_clone814/pure831_gen180_asym.yaml
name: walk_clone814_asym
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
  symmetric: false
  init_file: results/walk_clone814/pure831_gen180_asym.yaml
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
  seed: 832
  diagonal: true   # sep-CMA-ES
output: ../runs
