# written by tools/track_shoot.py: {"source": "/work/main/experiments/results/walk_stand20_cfade17_s042/best.yaml", "source_campaign": "/work/main/experiments/results/walk_stand20_cfade17_s042/campaign.yaml", "pure_campaign": "/work/main/experiments/tolt_snap71.yaml", "starts": [4.5, 5.78, 7.06, 8.34, 9.62, 10.9], "window": 8.0, "init": "/work/main/experiments/results/track83_s042_w4/best.yaml", "popsize": 24, "sigma": 0.7, "seed": 8501, "method": "cma", "alive_cap": 0.5, "speed_band": 0.5, "contents": {"source": "1e319201d4f6ed5183a67145a940614ae7594be26cf014743e8f4d1e242f9110", "source_campaign": "d76315694d355d167b208c8da06345ab54f265aad367e90e14257bd54640be28", "pure_campaign": "6ad1e4fd950955fdca690297e385fdff2fdad09abda0fba22d900e6577686275", "init_file": "573e998a38b13341dc0ef9ff169de56ec46917766076fc3d89fcd18f4e6b2b3b", "init": "2bde1960374e1c2506badc776915c45339b8d8a706065ac2cba662d27bfd2187"}, "hoof_scale": 0.05}
name: tolt_snap71_track
simulation:
  duration: 20.0
  dt: 0.001
  control_dt: 0.005
  initial_state:
    state_file: states/start_0.yaml
    forward_speed: 0.0
    pitch: 0.0
    joint_offsets: {}
    ground_contact: false
    stance_at_rest: false
    joint_velocities: {}
  termination:
    min_com_height: 0.85
    height_reference: stand
controller:
  symmetric: true
  feedforward_harmonics: 0
  init_std_scale: 5.0
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 1.35
  speed_tolerance: 0.25
  speed_from: support
  weights:
    gait: 100.0
    mcot: 0.1
    joint_limit: 0.1
    effort: 0.0
    stepping: 30.0
    alternation: 30.0
    antiphase: 30.0
  min_advance: 0.1
  antiphase_start: 0.5
optimizer:
  sigma0: 1.0
  max_generations: 200
  progress_window: 300
  target_fitness: 30.0
  seed: 7101
  diagonal: true
  evaluate_mean: true
  robust_starts: 4
  robust_redraw: true
  robust_seed: 7101
  robust_speed_sd: 0.0125
  robust_angle_sd: 0.005
  robust_velocity_sd: 0.025
output: ../runs
