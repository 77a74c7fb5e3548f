# Issue 6, session 7: break the left-right in-phase attractor. walk_sup_st20's best lives 20 s
# but its forelimbs land together (antiphase term 0.72; a walk scores ~0). Same 20 s costs from
# that best plus the smooth antiphase term (correlation of the left and right hooves' fore-aft
# positions per girdle) at weight 100. Pure reflex controller. Narrower search (init std x 0.3):
# with x 1 most of walk_ap20's population falls. Window from 0.5 s, so that the start-up, where
# the forelimbs begin apart and lock in phase, grades how slowly they lock (after it r = 1
# exactly for every controller whose in-phase state is stable: no gradient).
name: walk_ap20_narrow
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
  symmetric: true
  init_file: results/walk_sup_st20/best.yaml
  init_use: best
  init_std_scale: 0.3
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
  seed: 503
  diagonal: true   # sep-CMA-ES
output: ../runs
