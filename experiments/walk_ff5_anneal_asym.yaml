# Issue 6, session 8: walk_ff5_anneal continued with left and right gains of their own
# (controller.symmetric: false). In walk_ff5_anneal (shared gains) the forelimbs alternate down to
# scale 0.4 but lock exactly in phase at scale 0 (hoof velocity r = 1.00: with shared gains the
# left = right state is invariant). From seed 851's best at scale 0.4
# (results/walk_ff5_anneal_s04/best.yaml, split by
#   python ../tools/split_sides.py results/walk_ff5_anneal_s04/best.yaml <its campaign> \
#     results/walk_ff5_anneal_s04/best_asym.yaml),
# scale 0.3 -> 0 in 0.1 steps of 75 generations (seed 861); walk_ff5_anneal_asym_fine.yaml
# takes 0.05 steps of 45 generations (seed 862).
name: walk_ff5_anneal_asym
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
  symmetric: false
  feedforward_harmonics: 2
  init_file: results/walk_ff5_anneal_s04/best_asym.yaml
  init_use: best
  init_std_scale: 1.0
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 1.4
  speed_tolerance: 0.15
  speed_from: support
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 50.0, alternation: 60.0,
            antiphase: 150.0}
  min_advance: 0.1
  antiphase_start: 1.0
optimizer:
  sigma0: 1.0
  max_generations: 75
  progress_window: 300
  seed: 861
  diagonal: true   # sep-CMA-ES
output: ../runs
sweep:
  field: controller.feedforward_scale
  values: [0.3, 0.2, 0.1, 0.0]
seeds: [861]
