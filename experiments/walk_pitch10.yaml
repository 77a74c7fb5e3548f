# Issue 6, session 9: the study's pure controller with a price on trunk pitch. Every controller
# so far rocks the trunk (pitch SD 6-10 deg about the stand's, peak to peak 25-42 deg; horses
# walk within a few degrees of level), and a rocking trunk moves both forelimbs together: the
# in-phase lock seen in every pure run. The pitch term (RMS deviation from the stand's pitch,
# rad) weighted 400 on walk_sup_st20's best (pure, shared gains, alive 20 s at 0.45 m/s with
# the forelimbs landing together, pitch SD 8 deg), 10 s horizon, antiphase 150 (velocity).
# Seed 901.
name: walk_pitch10
simulation:
  duration: 10.0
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
  symmetric: true
  init_file: results/walk_sup_st20/best.yaml
  init_use: best
  init_std_scale: 1.0
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 0.9
  speed_tolerance: 0.5
  speed_from: support
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 50.0, alternation: 30.0,
            antiphase: 150.0, pitch: 400.0}
  min_advance: 0.1
  antiphase_start: 1.0
optimizer:
  sigma0: 1.0
  max_generations: 4000
  progress_window: 300
  seed: 901
  diagonal: true   # sep-CMA-ES
output: ../runs
