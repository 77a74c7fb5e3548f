# Issue 6, session 5: any gait that repeats. s281's controller (results/s281_controller_seed.yaml:
# walk_fix_ww_s281's best without its init.* entries, written by
#   python -c "import yaml; d=yaml.safe_load(open('results/walk_fix_ww_s281/best.yaml'));
#   print(yaml.safe_dump({k: {n: v for n, v in d[k].items() if not n.startswith('init.')}
#   for k in ('parameters', 'mean', 'std')}, sort_keys=False))" > results/s281_controller_seed.yaml)
# from an upright push-off, with the plain (unmirrored) periodicity term: over 2-5 s the state
# must repeat after one stride (0.5-1.5 s), whatever the footfall order, bound included; the
# fall threshold is 85 % of the stand's COM height. Stepping (weight 30, without step_needs_support)
# keeps standing still from being the cheapest repeat.
name: any_per
simulation:
  duration: 5.0
  dt: 0.001
  control_dt: 0.005
  initial_state:
    forward_speed: 1.4
    ground_contact: true
    stance_at_rest: true
    joint_offsets: {l_hip: -0.25, l_knee: 0.1, r_hip: 0.05, l_elbow: -0.5, l_wrist: 0.8,
                    r_sct: -0.08, r_shoulder: -0.05}
  termination:
    min_com_height: 0.85
    height_reference: stand
controller:
  symmetric: true
  init_file: results/s281_controller_seed.yaml
  init_use: best
  init_std_scale: 1.0
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 1.25
  speed_tolerance: 0.35
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 30.0, periodicity: 50.0}
  step_needs_support: false   # a bound's steps count too
  periodicity_start: 2.0
  periodicity_min_lag: 0.5
  periodicity_max_lag: 1.5
  periodicity_mirror: false
optimizer:
  sigma0: 1.0
  max_generations: 4000
  progress_window: 300
  seed: 411
  diagonal: true   # sep-CMA-ES
output: ../runs
