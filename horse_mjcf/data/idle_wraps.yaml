# Wrapping cylinders no muscle path wraps on anywhere in the joint ranges widened by
# `margin` of each range per side (`samples` random postures). Derived by
# `python -m horse_mjcf.wraps` (horse_mjcf/wraps.py); the loader drops them from the
# tendon paths, which leaves tendon lengths and moment arms bit-equal.
samples: 20000
margin: 0.25
seed: 0
variants:
  17D50M:
  - l_brachioceph_sct_wrap
  - l_delt_teres_shoulder_wrap
  - l_ecr_elbow_wrap
  - l_gastroc_knee_wrap
  - l_hamstring_knee_wrap
  - l_iliopsoas_hip_wrap
  - l_lat_dorsi_sct_wrap
  - l_lat_dorsi_shoulder_wrap
  - l_lde_mtp_wrap
  - l_pect_asc_sct_wrap
  - l_pect_desc_sct_wrap
  - l_rhomboid_sct_wrap
  - l_sdf_h_knee_wrap
  - l_serr_cerv_sct_wrap
  - l_serr_thor_sct_wrap
  - l_triceps_long_shoulder_wrap
  - r_brachioceph_sct_wrap
  - r_delt_teres_shoulder_wrap
  - r_ecr_elbow_wrap
  - r_gastroc_knee_wrap
  - r_hamstring_knee_wrap
  - r_iliopsoas_hip_wrap
  - r_lat_dorsi_sct_wrap
  - r_lat_dorsi_shoulder_wrap
  - r_lde_mtp_wrap
  - r_pect_asc_sct_wrap
  - r_pect_desc_sct_wrap
  - r_rhomboid_sct_wrap
  - r_sdf_h_knee_wrap
  - r_serr_cerv_sct_wrap
  - r_serr_thor_sct_wrap
  - r_triceps_long_shoulder_wrap
  19D50M:
  - l_brachioceph_sct_wrap
  - l_delt_teres_shoulder_wrap
  - l_ecr_elbow_wrap
  - l_gastroc_knee_wrap
  - l_hamstring_knee_wrap
  - l_iliopsoas_hip_wrap
  - l_lat_dorsi_sct_wrap
  - l_lat_dorsi_shoulder_wrap
  - l_pect_asc_sct_wrap
  - l_pect_desc_sct_wrap
  - l_rhomboid_sct_wrap
  - l_sdf_h_knee_wrap
  - l_serr_cerv_sct_wrap
  - l_serr_thor_sct_wrap
  - l_triceps_long_shoulder_wrap
  - r_brachioceph_sct_wrap
  - r_delt_teres_shoulder_wrap
  - r_ecr_elbow_wrap
  - r_gastroc_knee_wrap
  - r_hamstring_knee_wrap
  - r_iliopsoas_hip_wrap
  - r_lat_dorsi_sct_wrap
  - r_lat_dorsi_shoulder_wrap
  - r_pect_asc_sct_wrap
  - r_pect_desc_sct_wrap
  - r_rhomboid_sct_wrap
  - r_sdf_h_knee_wrap
  - r_serr_cerv_sct_wrap
  - r_serr_thor_sct_wrap
  - r_triceps_long_shoulder_wrap
