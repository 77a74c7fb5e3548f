# Issue 6, session 9: NOT the study's controller. Can the hybrid walk with a level trunk? At pitch
# weight 400 no run lowered the rocking (pitch RMS 0.14 -> 0.17-0.20 rad while the other terms
# improved), and fading the pattern out of the robust hybrid (walk_ff10_robust_anneal) ended, at
# scale 0, with the forelimbs locked from 2 s on as before. From walk_ff10_robust seed 911's best
# at generation 11 (results/walk_ff10_robust_gen11/best.yaml), pitch weight 2000, 4 starts.
# Seed 915.
name: walk_ff10_level
simulation:
  duration: 10.0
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
  init_file: results/walk_ff10_robust_gen11/best.yaml
  init_use: best
  init_std_scale: 1.0
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 1.4
  speed_tolerance: 0.15
  speed_from: support
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 50.0, alternation: 60.0,
            antiphase: 150.0, pitch: 2000.0}
  min_advance: 0.1
  antiphase_start: 1.0
optimizer:
  sigma0: 1.0
  max_generations: 4000
  progress_window: 300
  seed: 915
  diagonal: true   # sep-CMA-ES
  robust_starts: 4
output: ../runs
