# Issue 6, session 30: THE STUDY'S CONTROLLER (pure reflex, constant gains, no pattern) aimed at
# walking speed from the start. Every pure campaign so far either began at rest (sessions 5-7:
# 0.45 m/s shuffles) or from a slow fade walk (session 24: 0.65 m/s). Here the start is the fast
# hybrid walk (results/walk_stand10_robust_best: 1.49 m/s, "walk", pattern scale 1) saved in
# mid-walk at 5 of its clock periods (5.438 s) with its activations, and the controller is that
# walk's reflexes refitted to reproduce its excitations without the pattern:
#   python tools/clone_reflexes.py results/walk_stand10_robust_best tolt_snap71.yaml \
#     results/tolt_snap71_start/clone.yaml --start 5.438 --end 15 --ridge 1e-6 \
#     --state results/tolt_snap71_start/state.yaml
# The horizon grows in a sweep (1.5 -> 3 -> 6 -> 12 -> 20 s), each stage ending once a candidate
# stays alive and in the speed band from all 4 starts (target_fitness), the next starting from it.
# Rerun to continue.
name: tolt_snap71
simulation:
  duration: 1.5
  dt: 0.001
  control_dt: 0.005
  initial_state:
    state_file: results/tolt_snap71_start/state.yaml
    forward_speed: 0.0
  termination:
    min_com_height: 0.85
    height_reference: stand
controller:
  symmetric: true
  feedforward_harmonics: 0
  init_file: results/tolt_snap71_start/clone.yaml   # written by tools/clone_reflexes.py
  init_std_scale: 5.0
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 1.35    # band 1.10-1.60 m/s
  speed_tolerance: 0.25
  speed_from: support
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 30.0, alternation: 30.0,
            antiphase: 30.0}
  min_advance: 0.1
  antiphase_start: 0.5
optimizer:
  sigma0: 1.0
  max_generations: 200
  progress_window: 300
  target_fitness: 30.0   # the hybrid itself scores 18-22 here (mostly the joint-limit and MCOT terms)
  seed: 7101
  diagonal: true
  evaluate_mean: true
  robust_starts: 4
  robust_redraw: true
  robust_seed: 7101
  robust_speed_sd: 0.0125
  robust_angle_sd: 0.005
  robust_velocity_sd: 0.025
sweep:
  field: simulation.duration
  values: [1.5, 3.0, 6.0, 12.0, 20.0]
  stop_unless_target: true
output: ../runs
