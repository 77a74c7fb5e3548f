# Issue 6, session 8: NOT the study's controller. walk_sup_st20's reflexes plus a periodic
# feedforward pattern (controller.feedforward_harmonics: 2; right side half a stride behind the
# left) to reach a walk at the target speed at all, in the 1.25-1.55 m/s band, 10 s. The walk it
# finds is the trajectory tools/clone_reflexes.py folds back into pure reflex gains.
name: walk_ff
simulation:
  duration: 10.0
  dt: 0.001
  control_dt: 0.005
  initial_state:
    forward_speed: 1.3
    ground_contact: true
    stance_at_rest: true
    joint_offsets: {l_hip: -0.25, l_knee: 0.1, r_hip: 0.05, l_elbow: -0.5, l_wrist: 0.8,
                    r_sct: -0.08, r_shoulder: -0.05}
  termination:
    min_com_height: 0.85
    height_reference: stand
controller:
  symmetric: true
  feedforward_harmonics: 2
  init_file: results/walk_sup_st20/best.yaml
  init_use: best
  init_std_scale: 1.0
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 1.4
  speed_tolerance: 0.15
  speed_from: support
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 50.0, alternation: 30.0,
            periodicity: 50.0, antiphase: 50.0}
  min_advance: 0.1
  periodicity_start: 2.0
  antiphase_start: 1.0
optimizer:
  sigma0: 1.0
  max_generations: 4000
  progress_window: 300
  seed: 801
  diagonal: true   # sep-CMA-ES
output: ../runs
