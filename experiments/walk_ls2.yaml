# Issue 6, session 5: the load-switch seed of walk_ls remade on the session-5 model and stand
# (infraspinatus in the supraspinatus group), with the periodicity term (weight 50, mirrored:
# the state must come back to its left-right mirror image after half a stride over 2-5 s) and
# the fall threshold from the stand's COM height. KF = 0.3 (not 1) in the six loaded extensors:
# with 1 the seed falls standing still after 0.4 s on this model (0.3: 1.9 s), and no C0 clips.
# Seed written by (from experiments/):
#   python ../tools/force_feedback_seed.py results/stand_upright/best.yaml --campaign walk_fix_ww.yaml \
#       --kf 0.3 --muscles vasti triceps_long biceps serr_thor triceps_short supraspin \
#       --pathway tib_cran-ddf_h=-1.0 --pathway brachioceph-triceps_long=-2 --pathway brachioceph-serr_thor=-2 \
#       --pathway delt_teres-supraspin=-0.5 --pathway hamstring-vasti=-1.0 --out results/walk_ls2_seed.yaml
name: walk_ls2
simulation:
  duration: 5.0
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
    height_reference: stand
controller:
  symmetric: true
  init_file: results/walk_ls2_seed.yaml
  init_use: best
  init_std_scale: 2.0
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 1.25
  speed_tolerance: 0.35
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 50.0, alternation: 30.0,
            periodicity: 50.0}
  periodicity_start: 2.0
optimizer:
  sigma0: 1.0
  max_generations: 4000
  progress_window: 300
  seed: 421
  diagonal: true   # sep-CMA-ES
output: ../runs
