# Issue 6, session 30: THE STUDY'S CONTROLLER (pure reflex, constant gains, no pattern), a speed
# curriculum that counts only the speed after the start-up. walk_pure_fast72/73 (10 s, speed over
# the whole run) passed stages up to 0.85-0.95 m/s while their walks slowed from the optimised
# push (init.forward_speed 1.4 m/s) to ~0.45 m/s: the mean over 10 s paid for a coast.
# measures.speed_start (new) scores the gait term from 4 s on, where the most robust pure 20 s
# locomotion (results/walk_pure_robust20_best, a shuffle with the forelimbs together) holds
# ~0.37-0.40 m/s. The band's floor then rises in a sweep over measures.target_speed (band
# +-0.1 m/s); a stage ends once a candidate is alive 12 s and in the band after 4 s from all 4
# redrawn starts (target_fitness: the start's in-band cost is ~62, mostly stepping and joint
# limits), the next stage starting from it. No alternation/antiphase terms: any gait the
# classifier names counts. Rerun to continue.
name: walk_pure_fast74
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
  symmetric: true
  init_file: results/walk_pure_robust20_best/best.yaml
  init_use: best
  init_std_scale: 1.0
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 0.45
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
  target_fitness: 75.0
  seed: 7401
  diagonal: true
  evaluate_mean: true
  robust_starts: 4
  robust_redraw: true
  robust_seed: 7401
sweep:
  field: measures.target_speed
  values: [0.45, 0.55, 0.65, 0.75, 0.85, 0.95, 1.05, 1.15, 1.25]
  stop_unless_target: true
output: ../runs
