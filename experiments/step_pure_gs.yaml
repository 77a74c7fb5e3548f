# Bootstrap test for the pure form (issue 6): can constant gains keep up the alternating
# forelimb steps the gait-state controller found (results/step_gs_alt)? Pure reflex
# controller, initialised with step_gs_alt's stance-phase parameters (its .swing. ones are
# ignored), started from step_gs_alt's state at t = 2 s mid-stepping
# (tools/save_state.py results/step_gs_alt --time 2.0 --out results/step_gs_alt/state_2s.yaml).
# Same cost as step_gs_alt: in place allowed, stepping weight 100.
name: step_pure_gs
simulation:
  duration: 4.0
  dt: 0.001
  control_dt: 0.005
  initial_state:
    state_file: results/step_gs_alt/state_2s.yaml
  termination:
    min_com_height: 0.85
controller:
  symmetric: true
  init_file: results/step_gs_alt/best.yaml
  init_use: best
  init_std_scale: 2.0
  optimize_initial_state: false
measures:
  target_speed: 0.5
  speed_tolerance: 0.8
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 100.0}
  min_advance: 0.0
optimizer:
  sigma0: 1.0
  max_generations: 4000
  progress_window: 400
  seed: 151
  diagonal: true   # sep-CMA-ES
output: ../runs
