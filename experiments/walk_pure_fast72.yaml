# Issue 6, session 30: THE STUDY'S CONTROLLER (pure reflex, constant gains, no pattern), a speed
# curriculum. The most robust pure 20 s locomotion (results/walk_pure_robust20_best: 0.43 m/s, a
# shuffle with the forelimbs together) was found with a 0.4-1.4 m/s band, so nothing ever asked it
# to go faster. Here the band's floor rises in a sweep over measures.target_speed (band +-0.1 m/s),
# each stage ending once a candidate is alive 10 s and in the band from all 4 redrawn starts
# (target_fitness 75: its in-band cost is ~62, mostly the stepping and joint-limit terms), the next
# stage starting from it. No alternation/antiphase terms: any gait the classifier names counts. Rerun to continue.
name: walk_pure_fast72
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
  target_speed: 0.55
  speed_tolerance: 0.1
  speed_from: support
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 50.0}
  min_advance: 0.1
  antiphase_start: 1.0
optimizer:
  sigma0: 1.0
  max_generations: 300
  progress_window: 300
  target_fitness: 75.0
  seed: 7201
  diagonal: true
  evaluate_mean: true
  robust_starts: 4
  robust_redraw: true
  robust_seed: 7201
sweep:
  field: measures.target_speed
  values: [0.55, 0.65, 0.75, 0.85, 0.95, 1.05, 1.15, 1.25]
  stop_unless_target: true
output: ../runs
