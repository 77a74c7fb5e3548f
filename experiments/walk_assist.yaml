# Issue 6, session 6, stage 1 of an assisted-training curriculum: an upward force on the torso
# (spring 5e4 N/m and damper toward the stand's root height, capped at 0.3 body weight, so the
# limbs must carry at least 70 % of the weight or the horse sinks to the fall line) and a pitch
# torque (2e4 N m/rad, capped at 0.2 BW x 1 m) catch stumbles while the optimiser looks for
# stepping cycles that carry the horse forward at 0.9-1.6 m/s; the assist term (weight 100:
# a first try at 30 let the hind limbs dangle while the aid and one forelimb held the horse)
# charges the mean aid load in body weights. A later stage would start from this best with a lower cap;
# only an unassisted replay counts. Pure reflex controller, from walk_sup_st's best.
name: walk_assist
simulation:
  duration: 10.0
  dt: 0.001
  control_dt: 0.005
  initial_state:
    forward_speed: 1.25
    ground_contact: true
    stance_at_rest: true
    joint_offsets: {l_hip: -0.25, l_knee: 0.1, r_hip: 0.05, l_elbow: -0.5, l_wrist: 0.8,
                    r_sct: -0.08, r_shoulder: -0.05}
  termination:
    min_com_height: 0.85
    height_reference: stand
  assist: {height_stiffness: 5.0e4, height_damping: 3000.0, max_force: 0.3, pitch_stiffness: 2.0e4, pitch_damping: 1000.0,
           max_torque: 0.2}
controller:
  symmetric: true
  init_file: results/walk_sup_st/best.yaml
  init_use: best
  init_std_scale: 2.0
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 1.25
  speed_tolerance: 0.35
  speed_from: support
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 50.0, alternation: 30.0,
            periodicity: 50.0, assist: 100.0}
  min_advance: 0.1
  periodicity_start: 2.0
optimizer:
  sigma0: 1.0
  max_generations: 4000
  progress_window: 300
  seed: 483
  diagonal: true   # sep-CMA-ES
output: ../runs
