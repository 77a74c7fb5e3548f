variant: 17D50M
model_sha256: 3997496d8222fc869bb6c61775d7829bdded32edb07275a85a39917507b626d5
seed: 21
parameters: 283
free_parameters: 91
versions:
  reflexctl: 0.1.0
  mujoco: 4.0.1
  numpy: 2.4.6
  cma: 4.6.0
  python: 3.11.7
notes:
- '/work/main/experiments/results/stand/best.yaml: 16 parameters not in the file take
  their defaults: init.forward_speed, init.pitch, init.l_sct, init.l_shoulder, init.l_elbow,
  init.l_wrist, init.l_hip, init.l_knee ...'
