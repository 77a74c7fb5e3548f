# Issue 6, session 16: NOT the study's controller until the scale reaches 0. walk_stand20_rfade26
# with the step criterion loosened again, 40 -> 50: rfade26 stepped 0.305 -> 0.3 at generation 11,
# then held 0.3 for 30 generations with a candidate alive 20 s from all 4 starts in 26 of them
# but at 0.86-0.92 m/s (bests 44.5-49.6 > 40). Every fade step costs speed that a hold wins back
# only slowly (~0.002 m/s a generation in session 14), so here the step is gated by survival from
# all 4 starts and the speed is left to CMA-ES's ranking (cost ~ 25 + 91 x (1.10 - v) when alive),
# to be won back at scale 0. From rfade26's best at 0.3 (gen 37, results/walk_stand20_rfade26_best/).
# Rerun to continue. Seed 2701.
name: walk_stand20_rfade27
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
  init_file: results/walk_stand20_rfade26_best/best.yaml
  feedforward_scale: 0.3
  init_use: best
  init_std_scale: 1.0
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
  max_generations: 2000
  progress_window: 300
  seed: 2701
  robust_starts: 4
  robust_redraw: true   # 3 new perturbed starts every generation
  robust_seed: 2701
  robust_speed_sd: 0.025   # half the default 0.05 m/s
  robust_angle_sd: 0.01    # half of 0.02 rad
  robust_velocity_sd: 0.05 # half of 0.1 rad/s
  fade_to: 0.0
  fade_step: 0.005
  fade_below: 50.0   # all 4 starts alive 20 s at >= ~0.83 m/s: the step gated by survival, speed left to the ranking
  diagonal: true   # sep-CMA-ES
output: ../runs
