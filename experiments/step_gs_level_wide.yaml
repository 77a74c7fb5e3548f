# Stage 2a of issue 6 (new): step in place before walking. In this sagittal-plane model the
# left and right limbs of a girdle stand at the same x, so unloading one of them costs no
# balance: alternating them is the easiest stepping there is. From the upright stand
# (results/stand_upright/best.yaml), no push, LF lifted a little to break the symmetry; any
# speed from -0.3 to 1.3 m/s scores, the stepping term (weight 100) asks for 3.2 steps per
# limb in 4 s, in place allowed (min_advance 0).
# NOT the study's controller: gait_state, from results/walk_gs_seed.yaml (stance = the
# upright stand, swing: extensors off, flexors driven; tools/swing_seed.py).
# step_gs_level: step_gs and step_gs_alt found forelimb stepping only by sitting back on the
# hind limbs (trunk pitched ~0.3 rad, hind limbs carrying ~88 % of the weight, forelimbs ~0.1
# BW each). Here the trunk has to stay level: initial pitch held at 0 and a fall when |pitch|
# exceeds 0.15 rad; left/right alternation required (step_needs_support, the default).
# step_gs_level_wide: restart of step_gs_level from its best (stalled after ~180
# generations with only the right forelimb stepping), spreads x3.
name: step_gs_level_wide
simulation:
  duration: 4.0
  dt: 0.001
  control_dt: 0.005
  initial_state:
    forward_speed: 0.0
    ground_contact: true
    joint_offsets: {l_elbow: -0.4, l_wrist: 0.6}
  termination:
    min_com_height: 0.85
    max_pitch: 0.15
controller:
  symmetric: true
  init_file: results/step_gs_level/best.yaml
  init_use: best
  init_std_scale: 3.0
  free: ["*", "!init.pitch"]
  optimize_initial_state: true
  optimize_initial_velocities: true
  gait_state: true
measures:
  target_speed: 0.5
  speed_tolerance: 0.8
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 100.0}
  min_advance: 0.0
optimizer:
  sigma0: 1.0
  max_generations: 4000
  progress_window: 400
  seed: 181
  diagonal: true   # sep-CMA-ES
output: ../runs
