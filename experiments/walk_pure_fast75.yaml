# Issue 6, session 30: THE STUDY'S CONTROLLER (pure reflex, constant gains, no pattern), a speed
# curriculum: walk_pure_fast74's (speed scored from 4 s on, see there), started from session 7's
# walk_ap20_asym instead: left and right gains of their own, ~0.5 m/s after the start-up, hind
# limbs no longer together. Its in-band cost here is ~47 (target_fitness 60). Rerun to continue.
name: walk_pure_fast75
simulation:
  duration: 12.0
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
  symmetric: false
  init_file: results/walk_ap20_asym/best.yaml
  init_use: best
  init_std_scale: 1.0
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 0.55
  speed_start: 4.0
  speed_tolerance: 0.1
  speed_from: support
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 50.0}
  min_advance: 0.1
  antiphase_start: 1.0
optimizer:
  sigma0: 1.0
  max_generations: 300
  progress_window: 300
  target_fitness: 60.0
  seed: 7501
  diagonal: true
  evaluate_mean: true
  robust_starts: 4
  robust_redraw: true
  robust_seed: 7501
sweep:
  field: measures.target_speed
  values: [0.55, 0.65, 0.75, 0.85, 0.95, 1.05, 1.15, 1.25]
  stop_unless_target: true
output: ../runs
