# Issue 6, session 5: walk_per with an asymmetric controller (controller.symmetric: false: left
# and right have their own gains, still constant, no phases). With shared gains the left-right
# symmetric motion is an invariant set of the model + controller, and every push-off best so far
# fell into it within ~1 s; with separate gains it no longer is. Seed: walk_fix_ww_s281's best
# with each parameter copied to both sides (results/s281_asym_seed.yaml), written by
#   python -c "import yaml; d=yaml.safe_load(open('results/walk_fix_ww_s281/best.yaml'));
#   sp=lambda n: [n] if n.startswith('init.') else (lambda b,k: [f'{s}_{b.split(\"-\")[0]}-{s}_{b.split(\"-\")[1]}.{k}'
#   if '-' in b else f'{s}_{b}.{k}' for s in 'lr'])(*n.rsplit('.',1));
#   print(yaml.safe_dump({k: {m: v for n, v in d[k].items() for m in sp(n)} for k in ('parameters','mean','std')},
#   sort_keys=False))" > results/s281_asym_seed.yaml
# Otherwise as walk_per (periodicity 50 mirrored, alternation 30, stepping 50, 5 s).
name: walk_per_asym
simulation:
  duration: 5.0
  dt: 0.001
  control_dt: 0.005
  initial_state:
    forward_speed: 1.4
    ground_contact: true
    stance_at_rest: true
    joint_offsets: {l_hip: -0.25, l_knee: 0.1, r_hip: 0.05, l_elbow: -0.5, l_wrist: 0.8,
                    r_sct: -0.08, r_shoulder: -0.05}   # walk_fix_ww's, so s281's start is within bounds
  termination:
    min_com_height: 0.7
    height_reference: stand
controller:
  symmetric: false
  init_file: results/s281_asym_seed.yaml
  init_use: best
  init_std_scale: 1.0
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 1.25
  speed_tolerance: 0.35
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 50.0, alternation: 30.0,
            periodicity: 50.0}
  periodicity_start: 2.0
  periodicity_min_lag: 0.25
  periodicity_max_lag: 1.0
  periodicity_mirror: true
optimizer:
  sigma0: 1.0
  max_generations: 4000
  progress_window: 300
  seed: 441
  diagonal: true   # sep-CMA-ES
output: ../runs
