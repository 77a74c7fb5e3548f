variant: 17D50M
model_sha256: fe405e87132f604dc4f9cadd71ff261fb0fbb868f32bd7f633ae749249689960
seed: 8701
parameters: 297
free_parameters: 297
backend: local
workers: 2
versions:
  reflexctl: 0.1.0
  mujoco: 4.2.0
  numpy: 2.4.6
  cma: 4.6.0
  python: 3.11.7
notes: []
