# NOT the study's controller: the feedforward-pattern add-on in a short form (~10 min on 2 cores).
# The upright stand's reflexes (results/stand_upright/best.yaml) plus a 2-harmonic periodic pattern
# (controller.feedforward_harmonics: 2; the right side half a stride behind the left), pushed off
# at 1.3 m/s, 5 s, band 1.25-1.55 m/s, gait-shaping terms stepping, alternation and antiphase.
# It walks the 5 s at target speed with alternating footfalls within 100-150 generations: the
# first step of the hybrid lineage that became the teacher (walk_stand20_cfade17.yaml).
model:
  muscle_strength: 1.0
name: walk_ff5_stand_k10
simulation:
  duration: 5.0
  dt: 0.001
  control_dt: 0.005
  initial_state:
    forward_speed: 1.3
    ground_contact: true
    stance_at_rest: true
    joint_offsets: {l_hip: -0.25, l_knee: 0.1, r_hip: 0.05, l_elbow: -0.5, l_wrist: 0.8,
                    r_sct: -0.08, r_shoulder: -0.05}
  termination:
    min_com_height: 0.85
    height_reference: stand
controller:
  symmetric: true
  feedforward_harmonics: 2
  init_file: results/stand_upright/best.yaml
  init_use: best
  init_std_scale: 1.0
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 1.4
  speed_tolerance: 0.15
  speed_from: support
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 50.0, alternation: 30.0,
            antiphase: 50.0}
  min_advance: 0.1
  antiphase_start: 1.0
optimizer:
  sigma0: 1.0
  max_generations: 4000
  progress_window: 300
  seed: 1111
  diagonal: true   # sep-CMA-ES
output: ../runs
