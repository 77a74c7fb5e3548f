# THE STUDY'S CONTROLLER (pure reflex, constant gains, no pattern): the usual 20 s walking
# objective, from one start, for the pure controller that learnt to track the hybrid teacher
# (results/walk_stand20_cfade17_s042, 1.16 m/s) from 6 of its states over windows up to 8 s, hooves
# included. That tracker (results/walk_track86_start/init.yaml), started from the teacher's state at
# 10.9 s (results/walk_track86_start/state.yaml), walks 15.3 s at 1.12 m/s before it falls. Speed
# band 1.125-1.375 m/s (10 % about 1.25 m/s). Produced results/walk_track86/: 20 s, but on a knife
# edge (walk_track87.yaml makes it robust).
#   reflexctl optimize walk_track86.yaml            (rerun with --resume ../runs/<run> to continue)
name: walk_track86
simulation:
  duration: 20.0
  dt: 0.001
  control_dt: 0.005
  initial_state:
    state_file: results/walk_track86_start/state.yaml
    forward_speed: 0.0
    pitch: 0.0
    joint_offsets: {}
    ground_contact: false    # the state is the source's own: not set down, not re-planted
    stance_at_rest: false
    joint_velocities: {}
  termination:
    min_com_height: 0.85
    height_reference: stand
controller:
  symmetric: true
  feedforward_harmonics: 0
  init_file: results/walk_track86_start/init.yaml
  init_std_scale: 1.0        # the tracker's own CMA-ES spreads (as written at its generation 246)
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 1.25
  speed_tolerance: 0.125
  speed_from: support
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 30.0, alternation: 30.0,
            antiphase: 30.0}
  min_advance: 0.1
  antiphase_start: 0.5
optimizer:
  sigma0: 1.0
  max_generations: 400
  progress_window: 400
  seed: 8601
  diagonal: true
  evaluate_mean: true
output: ../runs
