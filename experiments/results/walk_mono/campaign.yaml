# Stage 2 of issue 6 (variant: fewer free parameters): initiate and keep a walk at 1.25 m/s from the standing controller,
# with the initial forward speed and joint offsets (per side, so the limbs can start in
# different phases) optimised. 3 s rollouts first; continue with longer ones from the best.
name: walk_mono
simulation:
  duration: 3.0
  dt: 0.001
  control_dt: 0.005
  initial_state: {forward_speed: 1.25}
controller:
  symmetric: true
  init_file: ../stand/best.yaml
  init_use: best
  init_std_scale: 2.0
  optimize_initial_state: true
  free: ["*", "!*-*"]   # antagonistic pathways held at the standing values: 91 free parameters
measures:
  target_speed: 1.25
  speed_tolerance: 0.25
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.01, effort: 0.0}
optimizer:
  sigma0: 1.0
  max_generations: 3000
  progress_window: 300
  seed: 11
output: ../../../runs
