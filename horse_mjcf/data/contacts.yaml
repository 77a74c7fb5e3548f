# Hoof contact spheres: a horseshoe of five per hoof. Offsets [x, y] m from the centre of
# the hoof's ground surface (sole landmark), y positive to the horse's left for a left hoof
# (mirrored for the right). Sphere bottoms lie on the sole plane.
radius: [0.02, E, "shoe-branch thickness scale"]
friction: [0.9, E, "steel shoe on firm ground"]
solref: [[0.004, 1.0], E, "contact time constant / damping ratio (MuJoCo standard form): stiff hoof on firm ground"]
spheres:
  toe:           [[0.065, 0.0],   D, "fore hoof 0.13-0.15 m long (horse_data 2)"]
  quarter_left:  [[0.015, 0.06],  D, "hoof 0.13-0.14 m wide"]
  quarter_right: [[0.015, -0.06], D, "hoof 0.13-0.14 m wide"]
  heel_left:     [[-0.055, 0.045], E, "shoe heels"]
  heel_right:    [[-0.055, -0.045], E, "shoe heels"]
# Besides the hooves, one capsule under the trunk (belly, r 0.22 m, 0.83 m above the floor
# at stand) collides with the floor only, so that a collapsed horse lies on the ground
# instead of passing through it. It never touches the floor in locomotion.
