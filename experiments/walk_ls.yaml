# Issue 6, session 4: walk_fix_ww's push-off set-up from a load-switch seed instead of an
# old walking controller: the current stand with positive force feedback (KF = 1) in the
# extensors that carry load at its fixed point and swing muscles inhibited by their force
# (C0 raised so the standing excitation is kept, rising by |KF| x F* when that extensor
# unloads), plus the alternation term (weight 30). Seed written by (from experiments/):
#   python ../tools/force_feedback_seed.py results/stand_upright/best.yaml --campaign walk_fix_ww.yaml \
#       --kf 1.0 --muscles vasti triceps_short triceps_long supraspin biceps serr_thor \
#       --pathway tib_cran-ddf_h=-1.0 --pathway brachioceph-triceps_long=-2 --pathway brachioceph-serr_thor=-2 \
#       --pathway delt_teres-supraspin=-0.5 --pathway hamstring-vasti=-1.0 --out results/walk_ls_seed.yaml
name: walk_ls
simulation:
  duration: 4.0
  dt: 0.001
  control_dt: 0.005
  initial_state:
    forward_speed: 1.4
    ground_contact: true
    stance_at_rest: true
    joint_offsets: {l_hip: -0.25, l_knee: 0.1, r_hip: 0.05, l_elbow: -0.5, l_wrist: 0.8,
                    r_sct: -0.08, r_shoulder: -0.05}
  termination:
    min_com_height: 0.85
controller:
  symmetric: true
  init_file: results/walk_ls_seed.yaml
  init_use: best
  init_std_scale: 2.0
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 1.25
  speed_tolerance: 0.35
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 50.0, alternation: 30.0}
optimizer:
  sigma0: 1.0
  max_generations: 4000
  progress_window: 300
  seed: 291
  diagonal: true   # sep-CMA-ES
output: ../runs
