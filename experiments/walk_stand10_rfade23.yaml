# Issue 6, session 15: NOT the study's controller until the scale reaches 0. walk_stand10_rfade22
# continued from its CMA-ES mean at generation 114 (scale 0.38; results/walk_stand10_rfade22_g114/,
# column `mean`, at its spreads) with fade_below 27 -> 36. Why: in rfade22's 119 generations a
# candidate walked 10 s from all 4 starts in 43, but only 10 met 27, the rest being alive and slower
# than the band's 1.10 m/s (cost ~ 25 + 91 x (1.10 - v)); 36 steps whenever all 4 walks live and the
# mean speed is >= ~1.0 m/s, while the cost still ranks faster walks first. The speed the fade
# loses is to be won back at scale 0. Rerun the same command to continue. Seed 2301.
name: walk_stand10_rfade23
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
  init_file: results/walk_stand10_rfade22_g114/best.yaml
  feedforward_scale: 0.38
  init_use: mean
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
  seed: 2301
  robust_starts: 4
  robust_redraw: true   # 3 new perturbed starts every generation
  fade_to: 0.0
  fade_step: 0.005
  fade_below: 36.0   # all 4 starts (3 of them new) alive 10 s, mean speed >= ~1.0 m/s
  diagonal: true   # sep-CMA-ES
output: ../runs
