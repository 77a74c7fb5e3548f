# Issue 6, session 18: NOT the study's controller until the pattern is gone (it starts at 0.29).
# Every clocked walk of the fade strides at its pattern's period: the reflexes time nothing, and the
# fade stalls where the clock can no longer carry a walk. The plain law u = C0 + KF F + KL L with
# C0 >= 0 cannot make a stretch reflex that stays silent until its muscle is stretched past a
# threshold (the length-triggered events, such as swing when the hip flexors are stretched, that
# time a reflex gait by the body's state). controller.length_offset: rectified (KL max(0, L - L0ref)
# per length pathway, SCONE's MuscleReflex form) can. Start: rfade31's 0.29 walk converted exactly by
# tools/rectify.py (every threshold 0.01 below the shortest length its source reached in a 20 s
# replay, C0 moved by KL L0ref; results/walk_stand10_rect36_start/: the same walk, 20 s at 0.83 m/s).
# Otherwise rfade31's fade (10 s, 4 redrawn starts, fade_below 35), to compare its rate with
# rfade31's (0.295 -> 0.285 in 5 generations, then nothing lived at 0.285 for 21). Seed 3601.
name: walk_stand10_rect36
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
  length_offset: rectified
  feedforward_harmonics: 2
  init_file: results/walk_stand10_rect36_start/best.yaml
  feedforward_scale: 0.29
  init_use: best
  init_std_scale: 1.0
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 0.9     # band 0.75-1.05 m/s: no reward for speed above 0.75 while fading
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
  seed: 3601
  robust_starts: 4
  robust_redraw: true   # 3 new perturbed starts every generation
  robust_seed: 3601
  robust_speed_sd: 0.025   # half the default 0.05 m/s
  robust_angle_sd: 0.01    # half of 0.02 rad
  robust_velocity_sd: 0.05 # half of 0.1 rad/s
  fade_to: 0.0
  fade_step: 0.005
  fade_below: 35.0   # all 4 starts alive 10 s in the band
  diagonal: true   # sep-CMA-ES
output: ../runs
