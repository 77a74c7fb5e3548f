# 25 sagittal muscle groups of one side (mirrored to l_/r_), after vanbijlert2024:
# muscles with similar sagittal actions are aggregated; the group's line of action
# follows its heaviest member. Every figure: [value, tag, source-or-note].
#   mass      kg, of the whole group
#   fascicle  m, anatomical fascicle length of the heaviest member (reported beside the
#             tuned L0; the model's L0 is fitted to the joint ranges, not taken from here)
#   tuning    proximal -> range (0.75, 1.25) L0; distal -> (0.5, 1.5) L0 over the tuning ranges;
#             fascicle -> range (0.5, 1.5) L0 with L0 = the anatomical fascicle length and the
#             optimum at stand (not fitted; see gastroc)
#   delay     s, sensor-to-motor reflex loop delay of this muscle's own sensors (horse_data 4:
#             hip/SCT/shoulder 15-20 ms, stifle/elbow 25-30 ms, hock/carpus/digit 40-45 ms;
#             assigned by the most distal joint the group crosses)
#   crosses   joint: [action, wrap radius m]. The action is one of the joint's named
#             directions (joints.yaml); the radius is that of the wrapping cylinder at the
#             joint centre (roughly the moment arm), the side is chosen to give the action.
#   path      origin, via points, insertion: [segment, a, b]. Limb segment: a = fraction of
#             the way from its proximal to its distal landmark, b = offset in m perpendicular
#             to that line, positive cranially. torso: [torso, x, z] in the torso frame (world
#             at stand). One point per segment; consecutive points are one joint apart.
# Points and wrap radii are estimates [E] placed from the origins/insertions in horse_data 3.
_prox_delay: &hipdelay [0.0175, E, "muscle acting at hip / SCT / shoulder level: 15-20 ms"]
_mid_delay: &middelay [0.0275, E, "most distal joint stifle or elbow: 25-30 ms"]
_dist_delay: &distdelay [0.0425, E, "acts on hock, carpus or digit: 40-45 ms"]

muscles:
  # ---------------------------------------------------------------- hindlimb
  glut_med:
    members: gluteus medius
    mass: [9.0, E, "8-10 kg, not found (horse_data 3)"]
    fascicle: [0.125, E, "100-150 mm"]
    tuning: proximal
    delay: *hipdelay
    crosses: {hip: [extend, 0.06]}
    path: [[torso, -0.40, 1.38], [thigh, -0.20, -0.05]]
  bf_vert:
    members: biceps femoris vertebral head (cranial part, to patella and tibial crest)
    mass: [6.112, R, payne2005h]
    fascicle: [0.258, R, payne2005h]
    tuning: proximal
    delay: *middelay
    crosses: {hip: [extend, 0.10], knee: [extend, 0.06]}
    path: [[torso, -0.80, 1.30], [thigh, 0.55, -0.10], [crus, 0.10, 0.06]]
  hamstring:
    members: "semimembranosus (heaviest), semitendinosus, biceps femoris intermediate + caudal heads"
    mass: [9.316, E, "BF int 0.870 + caud 0.946 [R payne2005h] + semitendinosus 3.0 [E] + semimembranosus 4.5 [E]"]
    fascicle: [0.225, E, "semimembranosus 200-250 mm"]
    tuning: proximal
    delay: *middelay
    crosses: {hip: [extend, 0.12], knee: [flex, 0.06]}
    path: [[torso, -0.88, 1.15], [thigh, 0.50, -0.06], [crus, 0.40, -0.05]]
  iliopsoas:
    members: iliacus, psoas major
    mass: [2.5, E, "2-3 kg, not found"]
    fascicle: [0.20, E, "150-250 mm"]
    tuning: proximal
    delay: *hipdelay
    crosses: {hip: [flex, 0.05]}
    path: [[torso, -0.25, 1.22], [thigh, 0.25, 0.03]]
  rect_fem:
    members: rectus femoris
    mass: [2.291, R, payne2005h]
    fascicle: [0.098, R, payne2005h]
    tuning: proximal
    delay: *middelay
    crosses: {hip: [flex, 0.07], knee: [extend, 0.07]}
    path: [[torso, -0.54, 1.17], [thigh, 0.60, 0.09], [crus, 0.10, 0.07]]
  vasti:
    members: vastus lateralis, medialis, intermedius
    mass: [3.5, E, "vastus lateralis 1.734 kg [R payne2005h]; medialis + intermedius estimated"]
    fascicle: [0.155, R, "vastus lateralis (payne2005h)"]
    tuning: proximal
    delay: *middelay
    crosses: {knee: [extend, 0.07]}
    path: [[thigh, 0.30, 0.05], [crus, 0.10, 0.07]]
  gastroc:
    members: gastrocnemius medial + lateral heads
    mass: [1.625, D, "0.817 + 0.808 kg (payne2005h)"]
    fascicle: [0.052, D, "mass-weighted 48 / 56 mm (payne2005h)"]
    # Not fitted: fitting over the independent stifle x hock grid would give L0 0.266 m (5x the
    # fascicles) and F0 1.7 kN, leaving the hock extensors 0.42 kN m at best (0.77 N m/kg), a
    # hock that every gait optimisation collapses. In the horse the reciprocal apparatus makes
    # stifle and hock flex together, which cancels most of this muscle's excursion, so the grid
    # overstates it; L0 = fascicle gives F0 8.8 kN.
    tuning: fascicle
    delay: *distdelay
    crosses: {knee: [flex, 0.05], ankle: [extend, 0.09]}
    path: [[thigh, 0.55, -0.06], [crus, 0.50, -0.05], [metatarsus, -0.30, -0.10]]
  sdf_h:
    members: superficial digital flexor (hind)
    mass: [0.25, E, "hind SDF mostly tendon; fore SDF 0.241 kg (brown2003)"]
    fascicle: [0.005, E, "very short fibres"]
    tuning: distal
    delay: *distdelay
    crosses: {knee: [flex, 0.05], ankle: [extend, 0.10], mtp: [flex, 0.035]}
    path: [[thigh, 0.55, -0.07], [crus, 0.55, -0.06], [metatarsus, 0.50, -0.05], [hind_pastern, 0.60, -0.03]]
  ddf_h:
    members: deep digital flexor (hind, all heads)
    mass: [1.2, E, "not found"]
    fascicle: [0.08, E, "not found"]
    tuning: distal
    delay: *distdelay
    crosses: {ankle: [extend, 0.06], mtp: [flex, 0.04]}
    path: [[crus, 0.20, -0.05], [metatarsus, 0.50, -0.04], [hind_hoof, 0.30, -0.03]]
  tib_cran:
    members: tibialis cranialis (+ peroneus tertius, tendinous)
    mass: [0.309, R, payne2005h]
    fascicle: [0.040, R, payne2005h]
    tuning: distal
    delay: *distdelay
    crosses: {ankle: [flex, 0.05]}
    path: [[crus, 0.15, 0.05], [metatarsus, 0.20, 0.03]]
  lde:
    members: long digital extensor (hind)
    mass: [0.6, E, "not found"]
    fascicle: [0.07, E, "not found"]
    tuning: distal
    delay: *distdelay
    crosses: {ankle: [flex, 0.05], mtp: [extend, 0.03]}
    path: [[crus, 0.08, 0.06], [metatarsus, 0.50, 0.03], [hind_hoof, 0.20, 0.04]]
  # ---------------------------------------------------------------- forelimb
  rhomboid:
    members: "trapezius (heaviest), rhomboideus cervicis + thoracis"
    mass: [1.666, D, "0.678 + 0.555 + 0.433 kg (payne2005f)"]
    fascicle: [0.191, R, "trapezius (payne2005f)"]
    tuning: proximal
    delay: *hipdelay
    crosses: {sct: [retract, 0.04]}
    path: [[torso, 0.66, 1.62], [scapula, -0.30, 0.00]]
  serr_cerv:
    members: serratus ventralis cervicis
    mass: [2.101, R, payne2005f]
    fascicle: [0.292, R, payne2005f]
    tuning: proximal
    delay: *hipdelay
    crosses: {sct: [protract, 0.04]}
    path: [[torso, 0.85, 1.25], [scapula, 0.50, 0.00]]
  serr_thor:
    members: serratus ventralis thoracis
    mass: [2.991, R, payne2005f]
    fascicle: [0.049, R, payne2005f]
    tuning: proximal
    delay: *hipdelay
    crosses: {sct: [retract, 0.04]}
    path: [[torso, 0.22, 1.08], [scapula, 0.25, -0.03]]
  brachioceph:
    members: brachiocephalicus + omotransversarius
    mass: [2.426, R, payne2005f]
    fascicle: [0.693, R, payne2005f]
    tuning: proximal
    delay: *hipdelay
    crosses: {sct: [protract, 0.06], shoulder: [extend, 0.07]}
    path: [[torso, 1.10, 1.55], [scapula, 0.60, 0.10], [humerus, 0.35, 0.06]]
  pect_desc:
    members: pectoralis transversus + descendens
    mass: [1.541, R, payne2005f]
    fascicle: [0.200, R, payne2005f]
    tuning: proximal
    delay: *hipdelay
    crosses: {sct: [protract, 0.06], shoulder: [extend, 0.06]}
    path: [[torso, 0.85, 1.10], [scapula, 0.95, 0.09], [humerus, 0.70, 0.05]]
  pect_asc:
    members: "pectoralis profundus (heaviest) + subclavius"
    mass: [4.140, D, "2.837 + 1.303 kg (payne2005f)"]
    fascicle: [0.461, R, "pectoralis profundus (payne2005f)"]
    tuning: proximal
    delay: *hipdelay
    crosses: {sct: [retract, 0.06], shoulder: [flex, 0.05]}
    path: [[torso, 0.15, 0.95], [scapula, 0.90, -0.07], [humerus, 0.20, 0.05]]
  lat_dorsi:
    members: latissimus dorsi
    mass: [1.828, R, payne2005f]
    fascicle: [0.378, R, payne2005f]
    tuning: proximal
    delay: *hipdelay
    crosses: {sct: [retract, 0.06], shoulder: [flex, 0.06]}
    path: [[torso, -0.15, 1.50], [scapula, 0.00, -0.10], [humerus, 0.60, -0.05]]
  supraspin:
    # The infraspinatus (horse_data lists it, 1.0-1.5 kg [E]) fits no other group: it inserts
    # on the greater tubercle beside the supraspinatus and the paper's aggregation puts muscles
    # of like sagittal action in one group, so it joins this one and keeps the supraspinatus'
    # line of action (the infraspinatus' own sagittal arm changes sign with posture; it is
    # mainly the shoulder's lateral collateral). Coupled forelimb support capacity: 0.92 BW
    # with it, 0.71 BW without (python -m horse_mjcf.info).
    members: "supraspinatus + infraspinatus"
    mass: [2.420, E, "supraspinatus mid-range 1.170 kg (watson2007) + infraspinatus ~1.25 kg (1.0-1.5, not found)"]
    fascicle: [0.086, D, "mid-range of 47-124 mm (watson2007)"]
    tuning: proximal
    delay: *hipdelay
    crosses: {shoulder: [extend, 0.05]}
    path: [[scapula, 0.30, 0.05], [humerus, -0.20, 0.06]]
  delt_teres:
    members: "deltoideus (heaviest) + teres major"
    mass: [1.25, E, "deltoideus 0.6-0.9 + teres major ~0.5 kg, not found"]
    fascicle: [0.125, E, "deltoideus 100-150 mm"]
    tuning: proximal
    delay: *hipdelay
    crosses: {shoulder: [flex, 0.05]}
    path: [[scapula, 0.20, -0.08], [humerus, 0.45, -0.04]]
  biceps:
    members: "biceps brachii (heaviest) + brachialis"
    mass: [1.149, E, "biceps lateral 0.257 + medial 0.392 kg (mid-ranges, watson2007) + brachialis ~0.5 kg [E]"]
    fascicle: [0.031, D, "medial head mid-range 22-40 mm (watson2007)"]
    # Not fitted: fitting over the independent shoulder x elbow grid would give L0 0.170 m
    # (5.5x the fascicles) and F0 1.9 kN, less than the supraspinatus (4.6 kN), although the
    # biceps has the larger isometric capacity of the two (watson2007) and with its internal
    # tendon is the horse's passive shoulder stay; the single-limb shoulder capacity would be
    # 0.81 BW. L0 = fascicle gives F0 10.5 kN (1.44 BW); the MTU goes slack when the elbow
    # flexes with the shoulder extended and pulls passively (a stay) when the shoulder
    # flexes with the elbow straight, as the horse's biceps tendon does.
    tuning: fascicle
    delay: *middelay
    crosses: {shoulder: [extend, 0.06], elbow: [flex, 0.05]}
    # Humerus and forearm points placed so that the path wraps the elbow cylinder (0.052 m
    # elbow arm, tabled 0.05 m above); a line through [humerus, 0.50, 0.07] and [forearm,
    # 0.15, 0.04] would miss it and give 0.067 m. See triceps_long.
    path: [[scapula, 0.90, 0.07], [humerus, 0.70, 0.06], [forearm, 0.12, 0.03]]
  triceps_long:
    members: triceps brachii long head
    mass: [4.93, D, "mid-range of 3.200-6.663 kg (watson2007)"]
    fascicle: [0.226, D, "mid-range of 190-263 mm (watson2007)"]
    tuning: proximal
    delay: *middelay
    crosses: {shoulder: [flex, 0.06], elbow: [extend, 0.08]}
    # Origin at the distal caudal border of the scapula (infraglenoid region, where the long
    # head's fibres converge): shoulder arm 0.067 m (tabled 0.06 m above), fitted L0 0.226 m
    # (= the anatomical fascicle length). At the mid caudal border ([scapula, 0.50, -0.08]) the
    # arm would be 0.169 m, and biceps and triceps long head could never extend shoulder and
    # elbow together (biceps shoulder/elbow arm ratio 0.9 < the long head's 1.66: no Lombard
    # pairing), so one forelimb could hold only 0.49 BW with all muscles on, against 0.71 BW
    # with this origin and the supraspinatus alone in its group (0.92 BW with the
    # infraspinatus; python -m horse_mjcf.info, coupled).
    path: [[scapula, 0.80, -0.05], [humerus, 0.55, -0.07], [forearm, -0.25, -0.05]]
  triceps_short:
    members: triceps brachii lateral + medial heads
    mass: [1.055, D, "mid-ranges 0.877 + 0.178 kg (watson2007)"]
    fascicle: [0.207, D, "lateral head mid-range 175-240 mm (watson2007)"]
    tuning: proximal
    delay: *middelay
    crosses: {elbow: [extend, 0.08]}
    path: [[humerus, 0.30, -0.05], [forearm, -0.25, -0.05]]
  ecr:
    members: extensor carpi radialis
    mass: [1.0, E, "~1.0 kg, not found"]
    fascicle: [0.075, E, "60-90 mm"]
    tuning: distal
    delay: *distdelay
    crosses: {elbow: [flex, 0.04], wrist: [extend, 0.03]}
    path: [[humerus, 0.60, 0.07], [forearm, 0.40, 0.06], [fore_cannon, 0.20, 0.03]]
  carpal_flex:
    members: "DDF fore (heaviest), SDF fore, flexor carpi ulnaris + radialis, ulnaris lateralis (digital flexors act at the carpus only: MCP locked)"
    mass: [2.036, E, "SDF 0.241 + DDF 0.695 kg [R brown2003] + FCU, FCR, UL 1.1 kg [E]"]
    fascicle: [0.06, E, "DDF 'long fibres' (brown2003), length not given"]
    tuning: distal
    delay: *distdelay
    crosses: {wrist: [flex, 0.04]}
    path: [[forearm, 0.05, -0.06], [fore_cannon, 0.05, -0.05]]
