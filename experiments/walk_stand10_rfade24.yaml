# Issue 6, session 15: NOT the study's controller until the scale reaches 0. walk_stand10_rfade23
# continued from its best at 0.375 (generation 54; results/walk_stand10_rfade23_g54/) with the
# redrawn starts' perturbations halved. Why: rfade23 held 0.375 for 50 generations with every
# candidate falling in most of them, and its best walks 10 s from 1 of 7 perturbed starts at the
# default spreads (most fall at ~0.9 s: the start-up, not the walk) but from 8 of 11 at half of them
# and 10 of 11 at a quarter (tools/robustness.py --starts 12 --spread-scale 0.5 / 0.25).
# Its own robust_seed (rfade22 and rfade23 both drew from 0, so their generation g drew the same
# starts). Rerun the same command to continue. Seed 2401.
name: walk_stand10_rfade24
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
  init_file: results/walk_stand10_rfade23_g54/best.yaml
  feedforward_scale: 0.375
  init_use: best
  init_std_scale: 1.0
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 1.25
  speed_tolerance: 0.15
  speed_from: support
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 50.0, alternation: 30.0,
            antiphase: 50.0}
  min_advance: 0.1
  antiphase_start: 1.0
optimizer:
  sigma0: 1.0
  max_generations: 2000
  progress_window: 300
  seed: 2401
  robust_starts: 4
  robust_redraw: true   # 3 new perturbed starts every generation
  robust_seed: 2401
  robust_speed_sd: 0.025   # half the default 0.05 m/s
  robust_angle_sd: 0.01    # half of 0.02 rad
  robust_velocity_sd: 0.05 # half of 0.1 rad/s
  fade_to: 0.0
  fade_step: 0.005
  fade_below: 36.0   # all 4 starts (3 of them new) alive 10 s, mean speed >= ~1.0 m/s
  diagonal: true   # sep-CMA-ES
output: ../runs
