# Issue 6, session 11: NOT the study's model (muscle F0 x 2.0, model.muscle_strength). Does
# single-limb support capacity decide whether a gait emerges from the stand, and whether its
# forelimbs lock? walk_sup_st exactly (the recipe that first gave all four limbs stepping, from the
# stand; everything since descends from its seed 471), on the stronger model, from the upright
# stand re-tuned on it (results/stand_strong20/, stand_strong20.yaml). Seed 471 again: the control is
# walk_sup_st's own history at strength 1 (results/walk_sup_st/history.csv, 1070 generations).
model:
  muscle_strength: 2.0
name: walk_sup_st_strong20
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
  init_file: results/stand_strong20/best.yaml
  init_use: best
  init_std_scale: 2.0
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 0.9
  speed_tolerance: 0.5
  speed_from: support
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 50.0, alternation: 30.0,
            periodicity: 50.0}
  min_advance: 0.1
  periodicity_start: 2.0
optimizer:
  sigma0: 1.0
  max_generations: 4000
  progress_window: 300
  seed: 471
  diagonal: true   # sep-CMA-ES
output: ../runs
