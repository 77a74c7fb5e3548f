# Issue 6, session 17: NOT the study's controller (the pattern is at 0.29). Every clocked walk of
# the fade strides at exactly its pattern's period (tools/entrainment.py): the clock, not the
# reflexes, times it, and the walk cannot speed up under it. Here each limb's clock restarts at its
# own touchdowns (new controller.feedforward_reset), so the body takes part in the timing. Start:
# rfade31's 0.29 walk with ff.td_fore / ff.td_hind at the clock angles of its steady touchdowns
# (results/walk_stand10_reset34_start/): it replays the clocked walk to 4.5 mm for 5 s and then
# drifts off and falls at 9.6 s, so first it has to become a walk again. Rerun to continue. Seed 3401.
name: walk_stand10_reset34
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
  init_file: results/walk_stand10_reset34_start/best.yaml
  feedforward_scale: 0.29
  feedforward_reset: 1.0        # each limb's pattern clock restarts at its touchdowns ...
  feedforward_reset_after: 2.0  # ... from 2 s on (the start-up's landings are far from the walk's)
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
  max_generations: 400
  progress_window: 300
  seed: 3401
  robust_starts: 4
  robust_redraw: true   # 3 new perturbed starts every generation
  robust_seed: 3401
  robust_speed_sd: 0.025   # half the default 0.05 m/s
  robust_angle_sd: 0.01    # half of 0.02 rad
  robust_velocity_sd: 0.05 # half of 0.1 rad/s
  diagonal: true   # sep-CMA-ES
output: ../runs
