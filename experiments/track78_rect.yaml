# Issue 6, session 31: THE STUDY'S CONTROLLER (pure reflex, constant gains, no pattern), SCONE's
# rectified length reflexes (KL max(0, L - L0ref)), for tools/track_shoot.py: tracking the fast hybrid
# walk (results/walk_stand10_robust_best, 1.49-1.54 m/s, "walk") from 6 of its mid-walk states.
# This file gives the model, time steps, termination and layout; the tool holds init.* at 0 and
# starts every rollout from the source's state. The seed is track77's plain best at generation ~160,
# converted exactly (tools/rectify.py --margin 0.1, thresholds 0.1 below the shortest lengths of its
# first 0.75 s from start 0):
#   python tools/rectify.py ../runs/track77_w05/best.yaml results/track78_seed/seed.yaml \
#     --campaign ../runs/track77_w05/campaign.yaml --duration 0.75 --margin 0.1
#   python tools/track_shoot.py results/walk_stand10_robust_best track78_rect.yaml ../runs/track78_w05 \
#     --starts 4.5 5.77 7.04 8.31 9.58 10.85 --window 0.5 --generations 400 --sigma 1.0 --seed 7801
name: track78_rect
simulation:
  duration: 1.5
  dt: 0.001
  control_dt: 0.005
  initial_state:
    forward_speed: 0.0
  termination:
    min_com_height: 0.85
    height_reference: stand
controller:
  symmetric: true
  feedforward_harmonics: 0
  length_offset: rectified
  init_file: results/track78_seed/seed.yaml
  init_std_scale: 1.0
  optimize_initial_state: true
measures:
  target_speed: 1.35
  speed_tolerance: 0.25
optimizer:
  diagonal: true
output: ../runs
