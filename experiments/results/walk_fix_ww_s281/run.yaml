variant: 17D50M
model_sha256: 548a1ca5b39fc0ce4d5573d28f36a7684b0858de241e203b7a5056edfd765bc4
seed: 281
parameters: 297
free_parameters: 297
versions:
  reflexctl: 0.1.0
  mujoco: 4.0.1
  numpy: 2.4.6
  cma: 4.6.0
  python: 3.11.7
notes:
- '/work/main/experiments/results/walk_wide/best.yaml: 14 parameters not in the file
  take their defaults: init.l_sct.vel, init.l_shoulder.vel, init.l_elbow.vel, init.l_wrist.vel,
  init.l_hip.vel, init.l_knee.vel, init.l_ankle.vel, init.r_sct.vel ...'
