# Stage of gait_pipeline.yaml: the study's usual objective (20 s at 1.25 m/s +- 10 %, one start)
# from the teacher's state at 10.9 s, continuing the tracker's best.
name: walk20
simulation:
  duration: 20.0
  initial_state:
    state_file: ../results/walk_track86_start/state.yaml   # the teacher's state at 10.9 s
    ground_contact: false
    stance_at_rest: false
  termination: {min_com_height: 0.85, height_reference: stand}
controller:
  symmetric: true
  init_file: ../results/walk_stand20_cfade17_s042/best.yaml   # replaced by the previous stage's best
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 1.25
  speed_tolerance: 0.125
  speed_from: support
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 30.0, alternation: 30.0, antiphase: 30.0}
  min_advance: 0.1
  antiphase_start: 0.5
optimizer:
  sigma0: 1.0
  diagonal: true
  evaluate_mean: true
  max_generations: 60
  progress_window: 400
  seed: 8601
output: ../../runs
