# Stage 2 of issue 6 (variant, population 64): as walk_mono.yaml, but the limbs start in alternating
# positions (left hind protracted, right hind retracted, forelimbs the other way round),
# because a symmetric controller started from a left-right symmetric posture stays
# symmetric in this sagittal model and only finds in-phase (bounding) hops.
name: walk_alt_pop64
simulation:
  duration: 3.0
  dt: 0.001
  control_dt: 0.005
  initial_state:
    forward_speed: 1.25
    joint_offsets: {l_hip: -0.2, r_hip: 0.2, l_sct: 0.1, r_sct: -0.1, l_shoulder: 0.1, r_shoulder: -0.1}
controller:
  symmetric: true
  init_file: ../stand/best.yaml
  init_use: best
  init_std_scale: 2.0
  optimize_initial_state: true
  free: ["*", "!*-*"]
measures:
  target_speed: 1.25
  speed_tolerance: 0.25
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.01, effort: 0.0}
optimizer:
  sigma0: 1.0
  max_generations: 3000
  progress_window: 300
  seed: 21
  population: 64   # IPOP-style: a larger population after the default one converged to hopping
output: ../../../runs
