variant: 17D50M
model_sha256: 4b6c64ca446ccda0443c4f280d454374a50f3e901479431cefe2820abad136f7
seed: 201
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
