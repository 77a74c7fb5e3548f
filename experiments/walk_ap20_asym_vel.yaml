# Issue 6, session 7: from results/walk_ap20_asym/ (split gains, 20 s at 0.56 m/s; forelimbs
# together, right hind stepping every other cycle) with the antiphase term on the hooves'
# velocities (the default signal, blind to slow drift of where they stand), weight 150.
name: walk_ap20_asym_vel
simulation:
  duration: 20.0
  dt: 0.001
  control_dt: 0.005
  initial_state:
    forward_speed: 1.0
    ground_contact: true
    stance_at_rest: true
    joint_offsets: {l_hip: -0.25, l_knee: 0.1, r_hip: 0.05, l_elbow: -0.5, l_wrist: 0.8,
                    r_sct: -0.08, r_shoulder: -0.05}
  termination:
    min_com_height: 0.85
    height_reference: stand
controller:
  symmetric: false
  init_file: results/walk_ap20_asym/best.yaml
  init_use: best
  init_std_scale: 0.5
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 0.9
  speed_tolerance: 0.5
  speed_from: support
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 50.0, alternation: 30.0,
            periodicity: 50.0, antiphase: 150.0}
  min_advance: 0.1
  periodicity_start: 2.0
  antiphase_start: 0.5
optimizer:
  sigma0: 1.0
  max_generations: 4000
  progress_window: 300
  seed: 507
  diagonal: true   # sep-CMA-ES
output: ../runs
