# Issue 6, session 25: NOT the study's controller until the pattern is gone (it starts at 0.13).
# fade52 (10 s training, 20 s validation, from the 0.175 walk's state) went 0.135 -> 0.125 and then
# held 0.125 for 156 generations. Its generation-85 mean walks 20 s at 0.13 from 7 of 8 starts
# (results/walk_snap_fade52_s013/), but the start state was still the 0.175 walk's, so each rollout
# began with a start-up transient. fade53 starts from that mean's own walk, saved at 6 clock periods
# (results/walk_snap_fade53_start/: state.yaml, params.yaml = the mean with its init offsets
# zeroed). From this state a joint-angle draw of 0.01 rad (fade52's) moves the stance hooves by ~1 cm
# and the mean falls at 2.6-3.8 s from 3 of 3 perturbed starts (0.005: 3 of 5 live 20 s; speed and
# velocity draws do not matter), so fade53 draws 0.005. Otherwise fade52's campaign. Rerun to continue.
name: walk_snap_fade53
simulation:
  duration: 10.0
  dt: 0.001
  control_dt: 0.005
  initial_state:
    state_file: results/walk_snap_fade53_start/state.yaml
    forward_speed: 0.0
  termination:
    min_com_height: 0.85
    height_reference: stand
controller:
  symmetric: true
  length_offset: rectified
  feedforward_harmonics: 2
  init_file: results/walk_snap_fade53_start/params.yaml   # fade52's generation-85 mean, init offsets zeroed
  feedforward_scale: 0.13
  init_std_scale: 1.0
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 0.60    # band 0.40-0.80 m/s
  speed_tolerance: 0.20
  speed_from: support
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 50.0, alternation: 30.0,
            antiphase: 50.0}
  min_advance: 0.1
  antiphase_start: 0.5
optimizer:
  sigma0: 1.0
  max_generations: 5000
  progress_window: 300
  seed: 5301
  robust_starts: 4
  robust_redraw: true
  robust_seed: 5301
  robust_speed_sd: 0.025
  robust_angle_sd: 0.005   # fade52: 0.01; from mid-walk 0.01 rad moves the stance hooves ~1 cm (1 of 4 starts live 20 s)
  robust_velocity_sd: 0.05
  fade_to: 0.0
  fade_step: 0.005
  fade_below: 60.0
  fade_count: 1
  fade_validate: 4
  fade_validate_min: 3
  fade_validate_duration: 20.0   # ... each rolled out 20 s, not the 10 s of training
  fade_needs_gait: true
  diagonal: true
  evaluate_mean: true
output: ../runs
