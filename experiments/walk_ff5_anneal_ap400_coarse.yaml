# Issue 6, session 8: walk_ff5_anneal_asym again from its scale-0.3 best (seed 861, copied to
# results/walk_ff5_anneal_asym_s03/best.yaml; forelimbs still alternating) with the antiphase
# weight at 400: in walk_ff5_anneal_asym the forelimbs locked exactly in phase again below scale
# 0.2 (once both forelimbs land on the same spot, the planar chains are identical and stay so).
# Scale 0.25 -> 0 in 0.05 steps of 40 generations (seed 871; 872 with 0.1 steps of 80).
name: walk_ff5_anneal_ap400_coarse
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
  init_file: results/walk_ff5_anneal_asym_s03/best.yaml
  init_use: best
  init_std_scale: 1.0
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 1.4
  speed_tolerance: 0.15
  speed_from: support
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 50.0, alternation: 60.0,
            antiphase: 400.0}
  min_advance: 0.1
  antiphase_start: 1.0
optimizer:
  sigma0: 1.0
  max_generations: 80
  progress_window: 300
  seed: 872
  diagonal: true   # sep-CMA-ES
output: ../runs
sweep:
  field: controller.feedforward_scale
  values: [0.2, 0.1, 0.0]
seeds: [872]
