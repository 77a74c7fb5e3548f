# Issue 6, session 12: NOT the study's controller until scale 0. walk_stand10_clone_fade (seed 1203)
# in 0.05 steps: its 0.5 -> 0.4 step did not recover (78.5 from generation 29 to 51; the clone
# lived 2.9 s). From the same 0.5 best (a clone to 0.45 lives 5.8 s, the best with the pattern
# simply cut to 0.45 2.8 s):
#   cd experiments && python ../tools/clone_fade.py walk_stand10_clone_fade_fine.yaml \
#       results/walk_stand10_clone_s05_best --scales 0.45 0.4 0.35 0.3 0.25 0.2 0.15 0.1 0.05 0 --workers 2
# Rerun the same command to continue. 4 starts, 10 s, target_fitness 24, 80 generations a stage
# at most. Seed 1204.
name: walk_stand10_clone_fade_fine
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
  init_file: results/walk_stand10_clone_s05_best/best.yaml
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
  max_generations: 80
  target_fitness: 24.0   # a stage ends once its best keeps all 4 starts alive at speed (gait term ~0)
  progress_window: 300
  seed: 1204
  robust_starts: 4
  diagonal: true   # sep-CMA-ES
output: ../runs
