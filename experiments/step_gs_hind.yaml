# Stage 2a of issue 6 (new): step in place before walking. In this sagittal-plane model the
# left and right limbs of a girdle stand at the same x, so unloading one of them costs no
# balance: alternating them is the easiest stepping there is. From the upright stand
# (results/stand_upright/best.yaml), no push, LF lifted a little to break the symmetry; any
# speed from -0.3 to 1.3 m/s scores, the stepping term (weight 100) asks for 3.2 steps per
# limb in 4 s, in place allowed (min_advance 0).
# NOT the study's controller: gait_state, from results/walk_gs_seed.yaml (stance = the
# upright stand, swing: extensors off, flexors driven; tools/swing_seed.py).
# step_gs_alt continued results/step_gs (whose forelimbs stepped in phase, both together)
# with measures.step_needs_support (now the default): a step counts only if the other limb
# of its girdle is loaded at lift-off, so left and right must alternate.
# step_gs_hind: from results/step_gs_alt (forelimbs alternate in place, hind limbs stay
# planted), only the hind-limb muscles' parameters (and the initial state) free, spreads x3.
name: step_gs_hind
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
controller:
  symmetric: true
  init_file: results/step_gs_alt/best.yaml
  init_use: best
  init_std_scale: 3.0
  free: ["glut_med.*", "glut_med-*", "bf_vert.*", "bf_vert-*", "hamstring.*", "hamstring-*", "iliopsoas.*", "iliopsoas-*", "rect_fem.*", "rect_fem-*", "vasti.*", "vasti-*", "gastroc.*", "gastroc-*", "sdf_h.*", "sdf_h-*", "ddf_h.*", "ddf_h-*", "tib_cran.*", "tib_cran-*", "lde.*", "lde-*", "init.*"]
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
  seed: 141
  diagonal: true   # sep-CMA-ES
output: ../runs
