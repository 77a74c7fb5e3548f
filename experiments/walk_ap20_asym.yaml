# Issue 6, session 7: walk_ap20_narrow with an asymmetric controller (controller.symmetric: false,
# left and right gains of their own, still constant): with shared gains the left = right state is
# invariant, so once the forelimbs lock in phase (r = 1 exactly) no nearby controller scores
# better on the antiphase term; with split gains it is not invariant and the term has a slope.
# Seed: results/walk_sup_st20/ with every gain copied to both sides (replays bit for bit), by
#   python ../tools/split_sides.py results/walk_sup_st20/best.yaml walk_ap20.yaml results/walk_sup_st20_asym_seed.yaml
name: walk_ap20_asym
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
  init_file: results/walk_sup_st20_asym_seed.yaml
  init_use: best
  init_std_scale: 0.5
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 0.9
  speed_tolerance: 0.5
  speed_from: support
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 50.0, alternation: 30.0,
            periodicity: 50.0, antiphase: 100.0}
  min_advance: 0.1
  periodicity_start: 2.0
  antiphase_start: 0.5
  antiphase_signal: position   # what these session-7 runs used (the velocity default came after them)
optimizer:
  sigma0: 1.0
  max_generations: 4000
  progress_window: 300
  seed: 504
  diagonal: true   # sep-CMA-ES
output: ../runs
