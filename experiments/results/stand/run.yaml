variant: 17D50M
model_sha256: c08568f8cdeae83fc21a246cc5e6af6d5cae4aad5c36790d60f8c5cef32a516f
seed: 123
parameters: 267
free_parameters: 267
versions:
  reflexctl: 0.1.0
  mujoco: 4.0.1
  numpy: 2.4.6
  cma: 4.6.0
  python: 3.11.7
notes: []
