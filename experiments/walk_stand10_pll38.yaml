# Issue 6, session 18: NOT the study's controller (the pattern starts at 0.29). Every clocked walk of
# the fade strides at exactly its clock's period; below the cliff (0.285) its walks speed up under
# the unchanged cadence and fall. New controller.feedforward_pll: from 2 s on, each limb's clock is
# pulled continuously (1/s) toward its hoof's own phase (fore-aft position and velocity relative
# to the COM), so the body times the pattern and a faster walk strides faster (session 17's
# touchdown reset did this only at landings). Start: rfade31's 0.29 walk with the hoof-phase
# centres and offsets of its own steady strides (tools/pll_calibrate.py;
# results/walk_stand10_pll38_start/): unoptimised it parts from the clocked walk at 2.2 s and
# falls at 6.25 s, so first it has to become a walk again. Otherwise rfade31's fade (10 s, 4
# redrawn starts, fade_below 35). Seed 3801.
name: walk_stand10_pll38
simulation:
  duration: 10.0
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
  feedforward_pll: 1.0        # 1/s: each limb clock pulled toward its hoof phase ...
  feedforward_pll_after: 2.0  # ... from 2 s on (after the start-up)
  feedforward_harmonics: 2
  init_file: results/walk_stand10_pll38_start/best.yaml
  feedforward_scale: 0.29
  init_use: best
  init_std_scale: 1.0
  optimize_initial_state: true
  optimize_initial_velocities: true
measures:
  target_speed: 0.9     # band 0.75-1.05 m/s: no reward for speed above 0.75 while fading
  speed_tolerance: 0.15
  speed_from: support
  weights: {gait: 100.0, mcot: 0.1, joint_limit: 0.1, effort: 0.0, stepping: 50.0, alternation: 30.0,
            antiphase: 50.0}
  min_advance: 0.1
  antiphase_start: 1.0
optimizer:
  sigma0: 1.0
  max_generations: 2000
  progress_window: 300
  seed: 3801
  robust_starts: 4
  robust_redraw: true   # 3 new perturbed starts every generation
  robust_seed: 3801
  robust_speed_sd: 0.025   # half the default 0.05 m/s
  robust_angle_sd: 0.01    # half of 0.02 rad
  robust_velocity_sd: 0.05 # half of 0.1 rad/s
  fade_to: 0.0
  fade_step: 0.005
  fade_below: 35.0   # all 4 starts alive 10 s in the band
  diagonal: true   # sep-CMA-ES
output: ../runs
