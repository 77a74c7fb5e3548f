# Stage of gait_pipeline.yaml: the study's controller taught to track the hybrid teacher over
# 4.0 s windows from 6 of its mid-walk states (multiple shooting). Run by the pipeline, which
# starts it from the previous stage's best.
name: track_w4
simulation:
  duration: 4.0
  initial_state: {ground_contact: false, stance_at_rest: false}   # each start is the teacher's own state
  termination: {min_com_height: 0.85, height_reference: stand}
controller:
  symmetric: true
  init_file: ../results/walk_stand20_cfade17_s042/best.yaml   # the teacher's reflex gains (its pattern is dropped)
  init_use: best
  optimize_initial_state: false
tracking:
  reference: ../results/walk_stand20_cfade17_s042
  start_times: [4.5, 5.78, 7.06, 8.34, 9.62, 10.9]
  alive_cap: 0.5
  speed_band: 0.5
  hoof_scale: 0.0
measures:
  target_speed: 1.25
  speed_tolerance: 0.125
  weights: {tracking: 1.0, gait: 0.0, mcot: 0.0, joint_limit: 0.0, effort: 0.0}
optimizer:
  population: 24
  sigma0: 1.0   # as the chain that found the published gait
  diagonal: true
  max_generations: 150
  progress_window: 100
  seed: 8301
output: ../../runs
