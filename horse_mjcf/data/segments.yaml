# Segments of the sagittal horse. Every figure: [value, tag, source-or-note].
# Frame: z up, x forward, y to the left; hinge axes along +y.
# Landmarks are joint centres in the square standing pose ('stand' keyframe), world
# coordinates [x, z] in metres, before the whole body is lowered onto the ground.
# Limb segments are given once (one side); the generator mirrors them to l_/r_ at
# y = +/- lateral_offset.
body_mass: [545.0, R, vanbijlert2024]
lateral_offset:
  fore: [0.17, E, "half the fore track width (chest breadth)"]
  hind: [0.19, E, "half the hind track width"]

landmarks:
  withers:      [[0.33, 1.61],   E, "withers height 1.61 m (vanbijlert2024), 0.29 m caudal of the shoulder joint (horse_data 2)"]
  sct:          [[0.44, 1.3775], D, "a quarter of the way from the dorsal border (0.38, 1.47) to the shoulder joint, on the scapular spine"]
  scapula_dorsal: [[0.38, 1.47], E, "dorsal border ~1.45 m high; scapula 0.44 m at 57 deg to horizontal"]
  shoulder:     [[0.62, 1.10],   E, "shoulder joint 1.08-1.13 m high, 1.24 m cranial of the hip"]
  elbow:        [[0.374, 0.928], D, "humerus 0.30 m, 35 deg below horizontal, caudoventral"]
  carpus:       [[0.374, 0.568], D, "radius 0.36 m vertical; carpus 0.55-0.58 m high"]
  fore_fetlock: [[0.374, 0.18],  E, "fetlock 0.17-0.19 m high; carpal rows + MC3 = 0.39 m"]
  fore_coffin:  [[0.454, 0.065], D, "P1+P2 0.14 m at 55 deg to ground"]
  fore_sole:    [[0.47, 0.0],    E, "centre of the fore hoof's ground surface"]
  hip:          [[-0.62, 1.11],  R, "hip joint height 1.11 m (vanbijlert2024)"]
  stifle:       [[-0.383, 0.80], D, "femur 0.39 m; stifle 0.78-0.82 m high"]
  hock:         [[-0.624, 0.50], D, "tibia 0.385 m; tarsus 0.48-0.52 m high"]
  hind_fetlock: [[-0.61, 0.17],  E, "fetlock ~0.17 m high; tarsal rows + MT3 = 0.33 m"]
  hind_coffin:  [[-0.545, 0.06], D, "hind pastern 0.128 m, steeper than fore (60 deg)"]
  hind_sole:    [[-0.535, 0.0],  E, "centre of the hind hoof's ground surface"]

# Rigid trunk parts (welded together: neck and atlanto-occipital joints locked).
# com: world [x, z] at stand. inertia: about the pitch (y) axis through the segment COM, kg m^2.
trunk:
  torso:
    mass: [369.1, D, "trunk 352.0 kg x 545/538 = 356.6 kg (buchner1997) + 12.5 kg not in Buchner's segment list (tail, 2.3 % BM) so the model totals 545 kg"]
    com: [[-0.05, 1.18], E, "46.9 % along S4 (-0.75, 1.36) -> C6 (0.75, 1.33), 0.15 m ventral of that line (buchner1997 x / y %)"]
    inertia: [68.0, D, "64 kg m^2 for a 347 kg trunk (2D gallop model, horse_data 1) x 369.1/347"]
  neck:
    mass: [27.2, D, "26.8 kg x 545/538 (buchner1997)"]
    com: [[0.93, 1.42], E, "46 % along C6 (0.72, 1.25) -> atlas (1.18, 1.62)"]
    inertia: [1.2, E, "m (0.3 L)^2, L = 0.7 m"]
  head:
    mass: [23.4, D, "23.1 kg x 545/538 (buchner1997)"]
    com: [[1.28, 1.30], E, "73 % along atlas (1.18, 1.62) -> facial crest, head hanging at ~50 deg"]
    inertia: [0.64, E, "m (0.3 L)^2, L = 0.55 m"]

# Limb segments, one side. proximal/distal: landmark names; com: fraction of the way from
# proximal to distal landmark; inertia about y through the COM, kg m^2.
limbs:
  scapula:      {limb: fore, parent: torso, proximal: sct, distal: shoulder, top: scapula_dorsal,
                 mass: [9.18, E, "45 % of scapula+upper arm 20.4 kg (buchner1997 x 545/538)"],
                 com: [0.35, E, "scapular centre, measured from the SCT hinge toward the shoulder"],
                 inertia: [0.16, E, "m (0.3 x 0.44 m)^2"]}
  humerus:      {limb: fore, parent: scapula, proximal: shoulder, distal: elbow,
                 mass: [11.22, E, "55 % of scapula+upper arm 20.4 kg"],
                 com: [0.5, E, "mid-shaft"],
                 inertia: [0.09, E, "m (0.3 x 0.30 m)^2"]}
  forearm:      {limb: fore, parent: humerus, proximal: elbow, distal: carpus,
                 mass: [6.79, D, "6.7 kg x 545/538 (buchner1997)"],
                 com: [0.35, R, buchner1997],
                 inertia: [0.10, E, "m (0.3 L)^2 (horse_data 1)"]}
  fore_cannon:  {limb: fore, parent: forearm, proximal: carpus, distal: fore_fetlock,
                 mass: [1.61, D, "1.59 kg x 545/538 (buchner1997)"],
                 com: [0.44, R, buchner1997],
                 inertia: [0.010, E, "m (0.3 L)^2 (horse_data 1)"]}
  fore_pastern: {limb: fore, parent: fore_cannon, proximal: fore_fetlock, distal: fore_coffin,
                 mass: [0.74, D, "0.73 kg x 545/538 (buchner1997)"],
                 com: [0.46, R, buchner1997],
                 inertia: [0.001, E, "horse_data 1"]}
  fore_hoof:    {limb: fore, parent: fore_pastern, proximal: fore_coffin, distal: fore_sole,
                 mass: [1.09, D, "1.08 kg x 545/538 (buchner1997)"],
                 com: [0.29, R, buchner1997],
                 inertia: [0.001, E, "horse_data 1"]}
  thigh:        {limb: hind, parent: torso, proximal: hip, distal: stifle,
                 mass: [18.84, D, "18.6 kg x 545/538 (buchner1997)"],
                 com: [0.59, R, buchner1997],
                 inertia: [0.35, E, "m (0.3 L)^2, 0.30-0.40 (horse_data 1)"]}
  crus:         {limb: hind, parent: thigh, proximal: stifle, distal: hock,
                 mass: [8.41, D, "8.3 kg x 545/538 (buchner1997)"],
                 com: [0.379, R, buchner1997],
                 inertia: [0.13, E, "m (0.3 L)^2 (horse_data 1)"]}
  metatarsus:   {limb: hind, parent: crus, proximal: hock, distal: hind_fetlock,
                 mass: [2.88, D, "2.84 kg x 545/538 (buchner1997)"],
                 com: [0.32, R, buchner1997],
                 inertia: [0.028, E, "m (0.3 L)^2 (horse_data 1)"]}
  hind_pastern: {limb: hind, parent: metatarsus, proximal: hind_fetlock, distal: hind_coffin,
                 mass: [0.90, D, "0.89 kg x 545/538 (buchner1997)"],
                 com: [0.43, R, buchner1997],
                 inertia: [0.001, E, "horse_data 1"]}
  hind_hoof:    {limb: hind, parent: hind_pastern, proximal: hind_coffin, distal: hind_sole,
                 mass: [1.00, D, "0.99 kg x 545/538 (buchner1997)"],
                 com: [0.31, R, buchner1997],
                 inertia: [0.001, E, "horse_data 1"]}
