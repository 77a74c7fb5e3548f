# Issue 6, session 11: NOT the study's model past the first step. Does single-limb support
# capacity (horse_mjcf.info: 0.92 BW fore, 0.83 BW hind at full activation; every gait found so
# far keeps triceps_long at full activation) hold the pure controller in its forelimb-locked
# bound? The study's pure controller, walk_pure_robust's costs and 10 s horizon unchanged, from
# walk_pure_robust20's best (results/walk_pure_robust20_best/), on models whose muscle F0 are
# scaled by model.muscle_strength 1.1 -> 2.0 (15 generations a step, each from the previous
# best, 4 starts). The control at strength 1 is walk_pure_robust (seed 912). Seed 1101.
name: walk_pure_strength
model:
  muscle_strength: 1.0
simulation:
  duration: 10.0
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
  init_file: results/walk_pure_robust20_best/best.yaml
  init_use: best
  init_std_scale: 1.0
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 0.9
  speed_tolerance: 0.5
  speed_from: support
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 50.0, alternation: 30.0,
            antiphase: 150.0, pitch: 400.0}
  min_advance: 0.1
  antiphase_start: 1.0
optimizer:
  sigma0: 1.0
  max_generations: 15
  progress_window: 300
  seed: 1101
  diagonal: true   # sep-CMA-ES
  robust_starts: 4
output: ../runs
sweep:
  field: model.muscle_strength
  values: [1.1, 1.25, 1.5, 1.75, 2.0]
