variant: 17D50M
model_sha256: 4b6c64ca446ccda0443c4f280d454374a50f3e901479431cefe2820abad136f7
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
