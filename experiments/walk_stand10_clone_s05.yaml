# Issue 6, session 12: NOT the study's controller. One fade step made as a fit: the 0.625 best of
# walk_stand10_fade_fast (results/walk_stand10_fade_s0625/) cloned into this campaign at
# feedforward_scale 0.5 (gains refitted to absorb the 0.125 of the pattern that is taken away):
#   python tools/clone_reflexes.py experiments/results/walk_stand10_fade_s0625 \
#       experiments/walk_stand10_clone_s05.yaml experiments/results/walk_stand10_clone_s05/clone.yaml --start 0.5 --dagger 3
# then optimised until all 4 starts walk 10 s (target_fitness 24). Seed 1202.
name: walk_stand10_clone_s05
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
  init_file: results/walk_stand10_clone_s05/clone.yaml
  feedforward_scale: 0.5
  init_use: best
  init_std_scale: 0.5
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 1.4
  speed_tolerance: 0.15
  speed_from: support
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 50.0, alternation: 30.0,
            antiphase: 50.0}
  min_advance: 0.1
  antiphase_start: 1.0
optimizer:
  sigma0: 1.0
  max_generations: 100
  target_fitness: 24.0   # a stage ends once its best keeps all 4 starts alive at speed (gait term ~0)
  progress_window: 300
  seed: 1202
  robust_starts: 4
  diagonal: true   # sep-CMA-ES
output: ../runs
