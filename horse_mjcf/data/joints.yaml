# Hinge joints of one limb (mirrored to l_/r_). Each sits at its child segment's proximal
# landmark; angle 0 is the 'stand' pose. Positive angle = rotation about +y, which swings
# the distal end of the child segment backward (caudally).
# directions: the sign of the angle change for each named motion.
# range: [min, max] deg relative to stand; beyond it the joint-limit torque acts.
# tuning: [min, max] deg, the "chosen set of joint ranges" over which muscle L0 is fitted
# (vanbijlert2024 L0 tuning): locomotion ranges of motion, narrower than the limit range,
# so that L0 (and with it F0 = m sigma / (rho L0)) stays near anatomical values. With the
# limit ranges as tuning ranges the elbow and shoulder extensors could not carry the
# standing forelimb load even at full activation.
# locked_in: variants in which the joint is welded (no degree of freedom).
limit_stiffness: [500.0, R, "N m/rad beyond each joint's range (vanbijlert2024)"]
limit_damping: [0.0, E, "no extra damping in the limit spring; joint damping below acts everywhere"]
joint_damping: [1.0, E, "N m s/rad, small viscous joint damping for all limb hinges (synovial friction)"]
hard_stop_margin: [10.0, E, "deg beyond the soft range where a rigid MuJoCo limit (bone stop) engages"]
root_damping: [0.0, E, "no damping on the root degrees of freedom"]
# Reciprocal apparatus (optional, horse_mjcf.add_reciprocal_apparatus; off in the committed XMLs,
# as in the study's model): the tendinous peroneus tertius (cranial) and the hind SDF (caudal)
# link stifle and hock so that they flex and extend together. Modelled as one passive fixed
# tendon per hind limb on (hock flexion - ratio x stifle flexion), a spring beyond the slack.
reciprocal_ratio: [1.0, E, "hock flexion per stifle flexion; the two joints move nearly 1:1 in the horse"]
reciprocal_stiffness: [10000.0, E, "N m/rad beyond the slack: tendinous straps, far stiffer than the 500 N m/rad joint-limit springs"]
reciprocal_slack: [3.0, E, "deg of play either side of the stand's stifle-hock relation"]

joints:
  sct:      {child: scapula,      directions: {retract: 1, protract: -1}, range: [[-25, 25], E, "scapular rotation +-25 deg"], tuning: [[-15, 15], E, "locomotion range of motion (walk/trot), narrower than the limit range"], locked_in: []}
  shoulder: {child: humerus,      directions: {extend: -1, flex: 1},      range: [[-30, 40], E, "shoulder extends ~25-30 deg, flexes ~40 deg from stand (horse_data 2)"], tuning: [[-15, 20], E, "locomotion range of motion (walk ~25-30 deg)"], locked_in: []}
  elbow:    {child: forearm,      directions: {extend: 1, flex: -1},      range: [[-60, 15], E, "elbow: flexion (forearm forward) ~60 deg, extension ~15 deg from stand"], tuning: [[-40, 5], E, "locomotion range of motion"], locked_in: []}
  wrist:    {child: fore_cannon,  directions: {extend: -1, flex: 1},      range: [[-5, 90], R, "firm carpal extension stop near 180 deg, slight hyperextension (horse_data 2); flexion estimated"], tuning: [[-10, 60], E, "swing flexion ~60 deg; 10 deg of loaded hyperextension"], locked_in: []}
  mcp:      {child: fore_pastern, directions: {extend: -1, flex: 1},      range: [[-35, 60], E, "fore fetlock"], tuning: [[-30, 45], E, "locomotion range of motion"], locked_in: [17D50M, 19D50M]}
  hip:      {child: thigh,        directions: {extend: 1, flex: -1},      range: [[-40, 25], E, "hip"], tuning: [[-30, 20], E, "locomotion range of motion"], locked_in: []}
  knee:     {child: crus,         directions: {extend: -1, flex: 1},      range: [[-20, 50], E, "stifle"], tuning: [[-15, 40], E, "locomotion range of motion"], locked_in: []}
  ankle:    {child: metatarsus,   directions: {extend: 1, flex: -1},      range: [[-50, 15], E, "hock"], tuning: [[-40, 10], E, "locomotion range of motion"], locked_in: []}
  mtp:      {child: hind_pastern, directions: {extend: -1, flex: 1},      range: [[-35, 60], E, "hind fetlock; extension = the fetlock sinking in stance"], tuning: [[-30, 45], E, "locomotion range of motion"], locked_in: [17D50M]}
