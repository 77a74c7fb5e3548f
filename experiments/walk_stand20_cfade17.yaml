# NOT the study's controller until the scale reaches 0: the hybrid teacher's campaign (reflexes
# plus a 2-harmonic feedforward pattern). A continuous fade of the pattern (optimizer.fade_to /
# fade_step / fade_below: the scale drops 0.005 after every generation whose best costs at most 27)
# from one start on a 20 s horizon, from a 0.43-scale hybrid walk
# (results/walk_stand10_cfade13_s043/best.yaml: 1.25-1.28 m/s from 5 s to 20 s). One start because
# 4-start gaits were no more robust for it and cost 4x a generation. Speed band 1.10-1.40 m/s.
# Its 0.42 step candidate is results/walk_stand20_cfade17_s042/ (20 s "walk" at 1.16 m/s), the
# teacher the pure controller was taught to track. Rerun the same command to continue.
name: walk_stand20_cfade17
simulation:
  duration: 20.0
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
  init_file: results/walk_stand10_cfade13_s043/best.yaml
  feedforward_scale: 0.43
  init_use: best
  init_std_scale: 0.5
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 1.25
  speed_tolerance: 0.15
  speed_from: support
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 50.0, alternation: 30.0,
            antiphase: 50.0}
  min_advance: 0.1
  antiphase_start: 1.0
optimizer:
  sigma0: 1.0
  max_generations: 800
  target_fitness: 24.0   # counts only at scale 0: alive 20 s at speed (gait term ~0)
  fade_to: 0.0
  fade_step: 0.005
  fade_below: 27.0
  progress_window: 300
  seed: 1701
  robust_starts: 1
  diagonal: true   # sep-CMA-ES
output: ../runs
