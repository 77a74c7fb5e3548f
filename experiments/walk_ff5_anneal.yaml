# Issue 6, session 8: fade the feedforward pattern out in steps. From walk_ff5_ap seed 814's
# hybrid walk (results/walk_ff5_ap_gen278/best.yaml: lateral sequence, 0.81 m/s, mean |pattern|
# 0.2), controller.feedforward_scale 0.8 -> 0 in 0.2 steps, each step 60 generations from the
# previous best; at scale 0 the controller is the study's pure one exactly (the ff.* parameters
# then have no effect). The feedforward cost term (walk_ff5_fade) moved nothing in 75
# generations: a penalty on the pattern alone is too weak a slope. Seeds 851 and 852.
name: walk_ff5_anneal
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
  max_generations: 60
  progress_window: 300
  seed: 851
  diagonal: true   # sep-CMA-ES
output: ../runs
sweep:
  field: controller.feedforward_scale
  values: [0.8, 0.6, 0.4, 0.2, 0.0]
seeds: [851, 852]
