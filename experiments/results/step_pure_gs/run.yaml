variant: 17D50M
model_sha256: 7538c3745d610c51b2eaa1e41494f80f847761773a7b8d40a0b07dade3e0efcd
seed: 151
parameters: 267
free_parameters: 267
versions:
  reflexctl: 0.1.0
  mujoco: 4.0.1
  numpy: 2.4.6
  cma: 4.6.0
  python: 3.11.7
notes:
- '/work/main/experiments/results/step_gs_alt/best.yaml: 105 names not in this layout
  were ignored: glut_med.swing.C0, glut_med.swing.KL, glut_med.swing.KF, bf_vert.swing.C0,
  bf_vert.swing.KL, bf_vert.swing.KF, hamstring.swing.C0, hamstring.swing.KL'
