# The README's main job: CMA-ES continues the published pure-reflex walk (results/walk_track87,
# the study's controller) towards a faster target, 1.35 m/s instead of 1.25, for a few
# generations from the same mid-walk start, then `--report` writes the best's report.
#   reflexctl optimize experiments/walk_faster.yaml --report
name: walk_faster
simulation:
  duration: 20.0
  initial_state:
    state_file: results/walk_track86_start/state.yaml
    ground_contact: false
    stance_at_rest: false
  termination: {min_com_height: 0.85, height_reference: stand}
controller:
  symmetric: true
  init_file: results/walk_track87/best.yaml
  init_use: best
  init_std_scale: 0.5
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 1.35
  speed_tolerance: 0.135
  speed_from: support
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 30.0, alternation: 30.0, antiphase: 30.0}
  min_advance: 0.1
  antiphase_start: 0.5
optimizer:
  population: 12
  sigma0: 1.0
  diagonal: true
  evaluate_mean: true
  max_generations: 6
  seed: 1350
output: ../runs
