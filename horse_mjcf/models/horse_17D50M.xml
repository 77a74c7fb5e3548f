<mujoco model="horse_17D50M">
  <compiler angle="radian" inertiafromgeom="false"/>

  <option timestep="0.001" integrator="implicitfast"/>

  <size nkey="1"/>

  <visual>
    <global offwidth="1280" offheight="720"/>
  </visual>

  <worldbody>
    <geom name="floor" size="0 0 0.05" type="plane" contype="0" rgba="0.75 0.8 0.75 1"/>
    <camera name="side" quat="0.707107 0.707107 0 0" pos="0 -5.2 1"/>
    <light name="sun" pos="0 -2 4" dir="0 0.371391 -0.928477" type="directional"/>
    <body name="torso" pos="-0.05 0 1.18">
      <inertial pos="0 0 0" mass="369.1" diaginertia="30.6 68 68"/>
      <joint name="root_x" type="slide" axis="1 0 0"/>
      <joint name="root_z" type="slide"/>
      <joint name="root_pitch" axis="0 1 0"/>
      <geom size="0.78 0.28 0.3" pos="0.03 0 0.08" type="ellipsoid" contype="0" conaffinity="0" group="1" rgba="0.55 0.38 0.25 1" mass="0"/>
      <geom name="trunk_floor" size="0.22 0.55" pos="0.05 0 -0.13" quat="0.707107 0 -0.707107 0" type="capsule" conaffinity="0" group="3" rgba="0.5 0.4 0.3 0.2"/>
      <geom name="l_glut_med_hip_wrap" size="0.06 0.01" pos="-0.57 0.19 -0.07" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
      <geom name="l_bf_vert_hip_wrap" size="0.1 0.01" pos="-0.57 0.19 -0.07" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
      <geom name="l_hamstring_hip_wrap" size="0.12 0.01" pos="-0.57 0.19 -0.07" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
      <geom name="l_iliopsoas_hip_wrap" size="0.05 0.01" pos="-0.57 0.19 -0.07" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
      <geom name="l_rect_fem_hip_wrap" size="0.07 0.01" pos="-0.57 0.19 -0.07" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
      <geom name="l_rhomboid_sct_wrap" size="0.04 0.01" pos="0.49 0.17 0.1975" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
      <geom name="l_serr_cerv_sct_wrap" size="0.04 0.01" pos="0.49 0.17 0.1975" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
      <geom name="l_serr_thor_sct_wrap" size="0.04 0.01" pos="0.49 0.17 0.1975" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
      <geom name="l_brachioceph_sct_wrap" size="0.06 0.01" pos="0.49 0.17 0.1975" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
      <geom name="l_pect_desc_sct_wrap" size="0.06 0.01" pos="0.49 0.17 0.1975" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
      <geom name="l_pect_asc_sct_wrap" size="0.06 0.01" pos="0.49 0.17 0.1975" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
      <geom name="l_lat_dorsi_sct_wrap" size="0.06 0.01" pos="0.49 0.17 0.1975" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
      <geom name="r_glut_med_hip_wrap" size="0.06 0.01" pos="-0.57 -0.19 -0.07" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
      <geom name="r_bf_vert_hip_wrap" size="0.1 0.01" pos="-0.57 -0.19 -0.07" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
      <geom name="r_hamstring_hip_wrap" size="0.12 0.01" pos="-0.57 -0.19 -0.07" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
      <geom name="r_iliopsoas_hip_wrap" size="0.05 0.01" pos="-0.57 -0.19 -0.07" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
      <geom name="r_rect_fem_hip_wrap" size="0.07 0.01" pos="-0.57 -0.19 -0.07" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
      <geom name="r_rhomboid_sct_wrap" size="0.04 0.01" pos="0.49 -0.17 0.1975" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
      <geom name="r_serr_cerv_sct_wrap" size="0.04 0.01" pos="0.49 -0.17 0.1975" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
      <geom name="r_serr_thor_sct_wrap" size="0.04 0.01" pos="0.49 -0.17 0.1975" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
      <geom name="r_brachioceph_sct_wrap" size="0.06 0.01" pos="0.49 -0.17 0.1975" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
      <geom name="r_pect_desc_sct_wrap" size="0.06 0.01" pos="0.49 -0.17 0.1975" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
      <geom name="r_pect_asc_sct_wrap" size="0.06 0.01" pos="0.49 -0.17 0.1975" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
      <geom name="r_lat_dorsi_sct_wrap" size="0.06 0.01" pos="0.49 -0.17 0.1975" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
      <site name="withers" size="0.02" pos="0.38 0 0.43"/>
      <site name="l_glut_med_p0" size="0.008" pos="-0.35 0.19 0.2" group="3"/>
      <site name="l_glut_med_hip_side" pos="-0.537237 0.19 0.0202362" group="4"/>
      <site name="l_bf_vert_p0" size="0.008" pos="-0.75 0.19 0.12" group="3"/>
      <site name="l_bf_vert_hip_side" pos="-0.726258 0.19 -0.104401" group="4"/>
      <site name="l_hamstring_p0" size="0.008" pos="-0.83 0.19 -0.03" group="3"/>
      <site name="l_hamstring_hip_side" pos="-0.750069 0.19 -0.136626" group="4"/>
      <site name="l_iliopsoas_p0" size="0.008" pos="-0.2 0.19 0.04" group="3"/>
      <site name="l_iliopsoas_hip_side" pos="-0.523535 0.19 -0.00487701" group="4"/>
      <site name="l_rect_fem_p0" size="0.008" pos="-0.49 0.19 -0.01" group="3"/>
      <site name="l_rect_fem_hip_side" pos="-0.511356 0.19 0.0254194" group="4"/>
      <site name="l_rhomboid_p0" size="0.008" pos="0.71 0.17 0.44" group="3"/>
      <site name="l_rhomboid_sct_side" pos="0.543694 0.17 0.232328" group="4"/>
      <site name="l_serr_cerv_p0" size="0.008" pos="0.9 0.17 0.07" group="3"/>
      <site name="l_serr_cerv_sct_side" pos="0.543694 0.17 0.232328" group="4"/>
      <site name="l_serr_thor_p0" size="0.008" pos="0.27 0.17 -0.1" group="3"/>
      <site name="l_serr_thor_sct_side" pos="0.427648 0.17 0.183072" group="4"/>
      <site name="l_brachioceph_p0" size="0.008" pos="1.15 0.17 0.37" group="3"/>
      <site name="l_brachioceph_sct_side" pos="0.538417 0.17 0.280396" group="4"/>
      <site name="l_pect_desc_p0" size="0.008" pos="0.9 0.17 -0.08" group="3"/>
      <site name="l_pect_desc_sct_side" pos="0.553042 0.17 0.269899" group="4"/>
      <site name="l_pect_asc_p0" size="0.008" pos="0.2 0.17 -0.23" group="3"/>
      <site name="l_pect_asc_sct_side" pos="0.39964 0.17 0.16508" group="4"/>
      <site name="l_lat_dorsi_p0" size="0.008" pos="-0.1 0.17 0.32" group="3"/>
      <site name="l_lat_dorsi_sct_side" pos="0.437758 0.17 0.27804" group="4"/>
      <site name="r_glut_med_p0" size="0.008" pos="-0.35 -0.19 0.2" group="3"/>
      <site name="r_glut_med_hip_side" pos="-0.537237 -0.19 0.0202362" group="4"/>
      <site name="r_bf_vert_p0" size="0.008" pos="-0.75 -0.19 0.12" group="3"/>
      <site name="r_bf_vert_hip_side" pos="-0.726258 -0.19 -0.104401" group="4"/>
      <site name="r_hamstring_p0" size="0.008" pos="-0.83 -0.19 -0.03" group="3"/>
      <site name="r_hamstring_hip_side" pos="-0.750069 -0.19 -0.136626" group="4"/>
      <site name="r_iliopsoas_p0" size="0.008" pos="-0.2 -0.19 0.04" group="3"/>
      <site name="r_iliopsoas_hip_side" pos="-0.523535 -0.19 -0.00487701" group="4"/>
      <site name="r_rect_fem_p0" size="0.008" pos="-0.49 -0.19 -0.01" group="3"/>
      <site name="r_rect_fem_hip_side" pos="-0.511356 -0.19 0.0254194" group="4"/>
      <site name="r_rhomboid_p0" size="0.008" pos="0.71 -0.17 0.44" group="3"/>
      <site name="r_rhomboid_sct_side" pos="0.543694 -0.17 0.232328" group="4"/>
      <site name="r_serr_cerv_p0" size="0.008" pos="0.9 -0.17 0.07" group="3"/>
      <site name="r_serr_cerv_sct_side" pos="0.543694 -0.17 0.232328" group="4"/>
      <site name="r_serr_thor_p0" size="0.008" pos="0.27 -0.17 -0.1" group="3"/>
      <site name="r_serr_thor_sct_side" pos="0.427648 -0.17 0.183072" group="4"/>
      <site name="r_brachioceph_p0" size="0.008" pos="1.15 -0.17 0.37" group="3"/>
      <site name="r_brachioceph_sct_side" pos="0.538417 -0.17 0.280396" group="4"/>
      <site name="r_pect_desc_p0" size="0.008" pos="0.9 -0.17 -0.08" group="3"/>
      <site name="r_pect_desc_sct_side" pos="0.553042 -0.17 0.269899" group="4"/>
      <site name="r_pect_asc_p0" size="0.008" pos="0.2 -0.17 -0.23" group="3"/>
      <site name="r_pect_asc_sct_side" pos="0.39964 -0.17 0.16508" group="4"/>
      <site name="r_lat_dorsi_p0" size="0.008" pos="-0.1 -0.17 0.32" group="3"/>
      <site name="r_lat_dorsi_sct_side" pos="0.437758 -0.17 0.27804" group="4"/>
      <body name="neck" pos="0.98 0 0.24">
        <inertial pos="0 0 0" mass="27.2" diaginertia="1.2 1.2 1.2"/>
        <geom size="0.13 0.295169" pos="0.02 0 0.015" quat="0.431996 0 -0.901875 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.55 0.38 0.25 1" mass="0"/>
      </body>
      <body name="head" pos="1.33 0 0.12">
        <inertial pos="0 0 0" mass="23.4" diaginertia="0.64 0.64 0.64"/>
        <geom size="0.09 0.259422" pos="0.02 0 0.09" quat="0.971232 0 -0.238134 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.55 0.38 0.25 1" mass="0"/>
      </body>
      <body name="l_scapula" pos="0.49 0.17 0.1975">
        <inertial pos="0.063 0 -0.097125" mass="9.18" diaginertia="0.16 0.16 0.16"/>
        <joint name="l_sct" range="-0.610865 0.610865" damping="1" axis="0 1 0" limited="true"/>
        <geom size="0.05 0.165383" pos="0.09 0 -0.13875" quat="0.958896 0 -0.283759 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.85 0.8 0.7 1" mass="0"/>
        <geom name="l_brachioceph_shoulder_wrap" size="0.07 0.01" pos="0.18 0 -0.2775" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
        <geom name="l_pect_desc_shoulder_wrap" size="0.06 0.01" pos="0.18 0 -0.2775" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
        <geom name="l_pect_asc_shoulder_wrap" size="0.05 0.01" pos="0.18 0 -0.2775" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
        <geom name="l_lat_dorsi_shoulder_wrap" size="0.06 0.01" pos="0.18 0 -0.2775" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
        <geom name="l_supraspin_shoulder_wrap" size="0.05 0.01" pos="0.18 0 -0.2775" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
        <geom name="l_delt_teres_shoulder_wrap" size="0.05 0.01" pos="0.18 0 -0.2775" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
        <geom name="l_biceps_shoulder_wrap" size="0.06 0.01" pos="0.18 0 -0.2775" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
        <geom name="l_triceps_long_shoulder_wrap" size="0.06 0.01" pos="0.18 0 -0.2775" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
        <site name="l_rhomboid_p1" size="0.008" pos="-0.054 0 0.08325" group="3"/>
        <site name="l_serr_cerv_p1" size="0.008" pos="0.09 0 -0.13875" group="3"/>
        <site name="l_serr_thor_p1" size="0.008" pos="0.0198312 0 -0.0857007" group="3"/>
        <site name="l_brachioceph_p1" size="0.008" pos="0.191896 0 -0.112081" group="3"/>
        <site name="l_brachioceph_shoulder_side" pos="0.28125 0 -0.325378" group="4"/>
        <site name="l_pect_desc_p1" size="0.008" pos="0.246507 0 -0.214648" group="3"/>
        <site name="l_pect_desc_shoulder_side" pos="0.251729 0 -0.341304" group="4"/>
        <site name="l_pect_asc_p1" size="0.008" pos="0.103273 0 -0.287843" group="3"/>
        <site name="l_pect_asc_shoulder_side" pos="0.102817 0 -0.256458" group="4"/>
        <site name="l_lat_dorsi_p1" size="0.008" pos="-0.0838961 0 -0.0544191" group="3"/>
        <site name="l_lat_dorsi_shoulder_side" pos="0.148042 0 -0.186976" group="4"/>
        <site name="l_supraspin_p0" size="0.008" pos="0.0959481 0 -0.0560404" group="3"/>
        <site name="l_supraspin_shoulder_side" pos="0.193924 0 -0.198721" group="4"/>
        <site name="l_delt_teres_p0" size="0.008" pos="-0.0311169 0 -0.0990353" group="3"/>
        <site name="l_delt_teres_shoulder_side" pos="0.154662 0 -0.201619" group="4"/>
        <site name="l_biceps_p0" size="0.008" pos="0.220727 0 -0.211657" group="3"/>
        <site name="l_biceps_shoulder_side" pos="0.254498 0 -0.338048" group="4"/>
        <site name="l_triceps_long_p0" size="0.008" pos="0.102052 0 -0.24921" group="3"/>
        <site name="l_triceps_long_shoulder_side" pos="0.160068 0 -0.183592" group="4"/>
        <body name="l_humerus" pos="0.18 0 -0.2775">
          <inertial pos="-0.123 0 -0.086" mass="11.22" diaginertia="0.09 0.09 0.09"/>
          <joint name="l_shoulder" range="-0.698132 0.872665" damping="1" axis="0 1 0" limited="true"/>
          <geom size="0.05 0.150083" pos="-0.123 0 -0.086" quat="0.886853 0 0.462052 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.85 0.8 0.7 1" mass="0"/>
          <geom name="l_biceps_elbow_wrap" size="0.05 0.01" pos="-0.246 0 -0.172" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
          <geom name="l_triceps_long_elbow_wrap" size="0.08 0.01" pos="-0.246 0 -0.172" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
          <geom name="l_triceps_short_elbow_wrap" size="0.08 0.01" pos="-0.246 0 -0.172" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
          <geom name="l_ecr_elbow_wrap" size="0.04 0.01" pos="-0.246 0 -0.172" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
          <site name="l_brachioceph_p2" size="0.008" pos="-0.0517191 0 -0.109373" group="3"/>
          <site name="l_pect_desc_p2" size="0.008" pos="-0.143549 0 -0.161377" group="3"/>
          <site name="l_pect_asc_p2" size="0.008" pos="-0.0205492 0 -0.0753772" group="3"/>
          <site name="l_lat_dorsi_p2" size="0.008" pos="-0.176251 0 -0.0622228" group="3"/>
          <site name="l_supraspin_p1" size="0.008" pos="0.0835809 0 -0.0147727" group="3"/>
          <site name="l_delt_teres_p1" size="0.008" pos="-0.133621 0 -0.0446182" group="3"/>
          <site name="l_biceps_p1" size="0.008" pos="-0.137819 0 -0.169573" group="3"/>
          <site name="l_biceps_elbow_side" pos="-0.18029 0 -0.126368" group="4"/>
          <site name="l_triceps_long_p1" size="0.008" pos="-0.175411 0 -0.0372319" group="3"/>
          <site name="l_triceps_long_elbow_side" pos="-0.134108 0 -0.109838" group="4"/>
          <site name="l_triceps_short_p0" size="0.008" pos="-0.102451 0 -0.0106228" group="3"/>
          <site name="l_triceps_short_elbow_side" pos="-0.134108 0 -0.109838" group="4"/>
          <site name="l_ecr_p0" size="0.008" pos="-0.107489 0 -0.160568" group="3"/>
          <site name="l_ecr_elbow_side" pos="-0.186923 0 -0.147385" group="4"/>
          <body name="l_forearm" pos="-0.246 0 -0.172">
            <inertial pos="0 0 -0.126" mass="6.79" diaginertia="0.1 0.1 0.1"/>
            <joint name="l_elbow" range="-1.22173 0.436332" damping="1" axis="0 1 0" limited="true"/>
            <geom size="0.04 0.18" pos="0 0 -0.18" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.85 0.8 0.7 1" mass="0"/>
            <geom name="l_ecr_wrist_wrap" size="0.03 0.01" pos="0 0 -0.36" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
            <geom name="l_carpal_flex_wrist_wrap" size="0.04 0.01" pos="0 0 -0.36" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
            <site name="l_biceps_p2" size="0.008" pos="0.03 0 -0.0432" group="3"/>
            <site name="l_triceps_long_p2" size="0.008" pos="-0.05 0 0.09" group="3"/>
            <site name="l_triceps_short_p1" size="0.008" pos="-0.05 0 0.09" group="3"/>
            <site name="l_ecr_p1" size="0.008" pos="0.06 0 -0.144" group="3"/>
            <site name="l_ecr_wrist_side" pos="0.0447708 0 -0.342692" group="4"/>
            <site name="l_carpal_flex_p0" size="0.008" pos="-0.06 0 -0.018" group="3"/>
            <site name="l_carpal_flex_wrist_side" pos="-0.0231505 0 -0.300334" group="4"/>
            <body name="l_fore_cannon" pos="0 0 -0.36">
              <inertial pos="0 0 -0.17072" mass="1.61" diaginertia="0.01 0.01 0.01"/>
              <joint name="l_wrist" range="-0.261799 1.74533" damping="1" axis="0 1 0" limited="true"/>
              <geom size="0.025 0.194" pos="0 0 -0.194" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.85 0.8 0.7 1" mass="0"/>
              <site name="l_ecr_p2" size="0.008" pos="0.03 0 -0.0776" group="3"/>
              <site name="l_carpal_flex_p1" size="0.008" pos="-0.05 0 -0.0194" group="3"/>
              <body name="l_fore_pastern" pos="0 0 -0.388">
                <inertial pos="0.0368 0 -0.0529" mass="0.74" diaginertia="0.001 0.001 0.001"/>
                <geom size="0.025 0.0700446" pos="0.04 0 -0.0575" quat="0.954176 0 -0.299245 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.85 0.8 0.7 1" mass="0"/>
                <body name="l_fore_hoof" pos="0.08 0 -0.115">
                  <inertial pos="0.00464 0 -0.01885" mass="1.09" diaginertia="0.001 0.001 0.001"/>
                  <geom size="0.065 0.065 0.03" pos="0.016 0 -0.035" type="box" contype="0" conaffinity="0" group="1" rgba="0.2 0.2 0.2 1" mass="0"/>
                  <geom name="LF_toe" size="0.02" pos="0.081 0 -0.045" conaffinity="0" group="2" friction="0.9" solref="0.004" rgba="0.9 0.3 0.2 1"/>
                  <geom name="LF_quarter_left" size="0.02" pos="0.031 0.06 -0.045" conaffinity="0" group="2" friction="0.9" solref="0.004" rgba="0.9 0.3 0.2 1"/>
                  <geom name="LF_quarter_right" size="0.02" pos="0.031 -0.06 -0.045" conaffinity="0" group="2" friction="0.9" solref="0.004" rgba="0.9 0.3 0.2 1"/>
                  <geom name="LF_heel_left" size="0.02" pos="-0.039 0.045 -0.045" conaffinity="0" group="2" friction="0.9" solref="0.004" rgba="0.9 0.3 0.2 1"/>
                  <geom name="LF_heel_right" size="0.02" pos="-0.039 -0.045 -0.045" conaffinity="0" group="2" friction="0.9" solref="0.004" rgba="0.9 0.3 0.2 1"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="l_thigh" pos="-0.57 0.19 -0.07">
        <inertial pos="0.13983 0 -0.1829" mass="18.84" diaginertia="0.35 0.35 0.35"/>
        <joint name="l_hip" range="-0.872665 0.610865" damping="1" axis="0 1 0" limited="true"/>
        <geom size="0.07 0.195108" pos="0.1185 0 -0.155" quat="0.947214 0 -0.320601 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.85 0.8 0.7 1" mass="0"/>
        <geom name="l_bf_vert_knee_wrap" size="0.06 0.01" pos="0.237 0 -0.31" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
        <geom name="l_hamstring_knee_wrap" size="0.06 0.01" pos="0.237 0 -0.31" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
        <geom name="l_rect_fem_knee_wrap" size="0.07 0.01" pos="0.237 0 -0.31" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
        <geom name="l_vasti_knee_wrap" size="0.07 0.01" pos="0.237 0 -0.31" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
        <geom name="l_gastroc_knee_wrap" size="0.05 0.01" pos="0.237 0 -0.31" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
        <geom name="l_sdf_h_knee_wrap" size="0.05 0.01" pos="0.237 0 -0.31" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
        <site name="l_glut_med_p1" size="0.008" pos="-0.0871215 0 0.0316323" group="3"/>
        <site name="l_bf_vert_p1" size="0.008" pos="0.0509069 0 -0.231235" group="3"/>
        <site name="l_bf_vert_knee_side" pos="0.328013 0 -0.27946" group="4"/>
        <site name="l_hamstring_p1" size="0.008" pos="0.0708342 0 -0.191441" group="3"/>
        <site name="l_hamstring_knee_side" pos="0.184394 0 -0.229697" group="4"/>
        <site name="l_iliopsoas_p1" size="0.008" pos="0.0830829 0 -0.0592794" group="3"/>
        <site name="l_rect_fem_p1" size="0.008" pos="0.213699 0 -0.131338" group="3"/>
        <site name="l_rect_fem_knee_side" pos="0.340531 0 -0.267275" group="4"/>
        <site name="l_vasti_p0" size="0.008" pos="0.110822 0 -0.0626323" group="3"/>
        <site name="l_vasti_knee_side" pos="0.340531 0 -0.267275" group="4"/>
        <site name="l_gastroc_p0" size="0.008" pos="0.0826842 0 -0.206941" group="3"/>
        <site name="l_gastroc_knee_side" pos="0.189238 0 -0.245822" group="4"/>
        <site name="l_sdf_h_p0" size="0.008" pos="0.0747399 0 -0.213015" group="3"/>
        <site name="l_sdf_h_knee_side" pos="0.190662 0 -0.244787" group="4"/>
        <body name="l_crus" pos="0.237 0 -0.31">
          <inertial pos="-0.091339 0 -0.1137" mass="8.41" diaginertia="0.13 0.13 0.13"/>
          <joint name="l_knee" range="-0.523599 1.0472" damping="1" axis="0 1 0" limited="true"/>
          <geom size="0.045 0.192406" pos="-0.1205 0 -0.15" quat="0.943292 0 0.331964 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.85 0.8 0.7 1" mass="0"/>
          <geom name="l_gastroc_ankle_wrap" size="0.09 0.01" pos="-0.241 0 -0.3" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
          <geom name="l_sdf_h_ankle_wrap" size="0.1 0.01" pos="-0.241 0 -0.3" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
          <geom name="l_ddf_h_ankle_wrap" size="0.06 0.01" pos="-0.241 0 -0.3" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
          <geom name="l_tib_cran_ankle_wrap" size="0.05 0.01" pos="-0.241 0 -0.3" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
          <geom name="l_lde_ankle_wrap" size="0.05 0.01" pos="-0.241 0 -0.3" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
          <site name="l_bf_vert_p2" size="0.008" pos="0.022676 0 -0.0675767" group="3"/>
          <site name="l_hamstring_p2" size="0.008" pos="-0.13538 0 -0.0886861" group="3"/>
          <site name="l_rect_fem_p2" size="0.008" pos="0.030472 0 -0.0738395" group="3"/>
          <site name="l_vasti_p1" size="0.008" pos="0.030472 0 -0.0738395" group="3"/>
          <site name="l_gastroc_p1" size="0.008" pos="-0.15948 0 -0.118686" group="3"/>
          <site name="l_gastroc_ankle_side" pos="-0.14407 0 -0.193508" group="4"/>
          <site name="l_sdf_h_p1" size="0.008" pos="-0.179326 0 -0.127423" group="3"/>
          <site name="l_sdf_h_ankle_side" pos="-0.395963 0 -0.260169" group="4"/>
          <site name="l_ddf_h_p0" size="0.008" pos="-0.08718 0 -0.0286861" group="3"/>
          <site name="l_ddf_h_ankle_side" pos="-0.335176 0 -0.281377" group="4"/>
          <site name="l_tib_cran_p0" size="0.008" pos="0.00282998 0 -0.0763139" group="3"/>
          <site name="l_tib_cran_ankle_side" pos="-0.169627 0 -0.263863" group="4"/>
          <site name="l_lde_p0" size="0.008" pos="0.027496 0 -0.0615767" group="3"/>
          <site name="l_lde_ankle_side" pos="-0.162965 0 -0.282378" group="4"/>
          <body name="l_metatarsus" pos="-0.241 0 -0.3">
            <inertial pos="0.00448 0 -0.1056" mass="2.88" diaginertia="0.028 0.028 0.028"/>
            <joint name="l_ankle" range="-1.0472 0.436332" damping="1" axis="0 1 0" limited="true"/>
            <geom size="0.025 0.165148" pos="0.007 0 -0.165" quat="0.999775 0 -0.0211978 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.85 0.8 0.7 1" mass="0"/>
            <geom name="l_sdf_h_mtp_wrap" size="0.035 0.01" pos="0.014 0 -0.33" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
            <geom name="l_ddf_h_mtp_wrap" size="0.04 0.01" pos="0.014 0 -0.33" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
            <geom name="l_lde_mtp_wrap" size="0.03 0.01" pos="0.014 0 -0.33" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
            <site name="l_gastroc_p2" size="0.008" pos="-0.10411 0 0.0947614" group="3"/>
            <site name="l_sdf_h_p2" size="0.008" pos="-0.0429551 0 -0.167119" group="3"/>
            <site name="l_sdf_h_mtp_side" pos="-0.0412785 0 -0.33896" group="4"/>
            <site name="l_ddf_h_p1" size="0.008" pos="-0.0329641 0 -0.166695" group="3"/>
            <site name="l_ddf_h_mtp_side" pos="-0.047485 0 -0.347765" group="4"/>
            <site name="l_tib_cran_p1" size="0.008" pos="0.032773 0 -0.0647284" group="3"/>
            <site name="l_lde_p1" size="0.008" pos="0.036973 0 -0.163728" group="3"/>
            <site name="l_lde_mtp_side" pos="0.0492842 0 -0.297457" group="4"/>
            <body name="l_hind_pastern" pos="0.014 0 -0.33">
              <inertial pos="0.02795 0 -0.0473" mass="0.9" diaginertia="0.001 0.001 0.001"/>
              <geom size="0.025 0.0638847" pos="0.0325 0 -0.055" quat="0.964605 0 -0.263698 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.85 0.8 0.7 1" mass="0"/>
              <site name="l_sdf_h_p3" size="0.008" pos="0.0131722 0 -0.0812619" group="3"/>
              <body name="l_hind_hoof" pos="0.065 0 -0.11">
                <inertial pos="0.0031 0 -0.0186" mass="1" diaginertia="0.001 0.001 0.001"/>
                <geom size="0.065 0.065 0.03" pos="0.01 0 -0.03" type="box" contype="0" conaffinity="0" group="1" rgba="0.2 0.2 0.2 1" mass="0"/>
                <geom name="LH_toe" size="0.02" pos="0.075 0 -0.04" conaffinity="0" group="2" friction="0.9" solref="0.004" rgba="0.9 0.3 0.2 1"/>
                <geom name="LH_quarter_left" size="0.02" pos="0.025 0.06 -0.04" conaffinity="0" group="2" friction="0.9" solref="0.004" rgba="0.9 0.3 0.2 1"/>
                <geom name="LH_quarter_right" size="0.02" pos="0.025 -0.06 -0.04" conaffinity="0" group="2" friction="0.9" solref="0.004" rgba="0.9 0.3 0.2 1"/>
                <geom name="LH_heel_left" size="0.02" pos="-0.045 0.045 -0.04" conaffinity="0" group="2" friction="0.9" solref="0.004" rgba="0.9 0.3 0.2 1"/>
                <geom name="LH_heel_right" size="0.02" pos="-0.045 -0.045 -0.04" conaffinity="0" group="2" friction="0.9" solref="0.004" rgba="0.9 0.3 0.2 1"/>
                <site name="l_ddf_h_p2" size="0.008" pos="-0.0265918 0 -0.022932" group="3"/>
                <site name="l_lde_p2" size="0.008" pos="0.0414558 0 -0.00542404" group="3"/>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="r_scapula" pos="0.49 -0.17 0.1975">
        <inertial pos="0.063 0 -0.097125" mass="9.18" diaginertia="0.16 0.16 0.16"/>
        <joint name="r_sct" range="-0.610865 0.610865" damping="1" axis="0 1 0" limited="true"/>
        <geom size="0.05 0.165383" pos="0.09 0 -0.13875" quat="0.958896 0 -0.283759 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.7 0.65 0.55 1" mass="0"/>
        <geom name="r_brachioceph_shoulder_wrap" size="0.07 0.01" pos="0.18 0 -0.2775" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
        <geom name="r_pect_desc_shoulder_wrap" size="0.06 0.01" pos="0.18 0 -0.2775" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
        <geom name="r_pect_asc_shoulder_wrap" size="0.05 0.01" pos="0.18 0 -0.2775" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
        <geom name="r_lat_dorsi_shoulder_wrap" size="0.06 0.01" pos="0.18 0 -0.2775" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
        <geom name="r_supraspin_shoulder_wrap" size="0.05 0.01" pos="0.18 0 -0.2775" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
        <geom name="r_delt_teres_shoulder_wrap" size="0.05 0.01" pos="0.18 0 -0.2775" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
        <geom name="r_biceps_shoulder_wrap" size="0.06 0.01" pos="0.18 0 -0.2775" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
        <geom name="r_triceps_long_shoulder_wrap" size="0.06 0.01" pos="0.18 0 -0.2775" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
        <site name="r_rhomboid_p1" size="0.008" pos="-0.054 0 0.08325" group="3"/>
        <site name="r_serr_cerv_p1" size="0.008" pos="0.09 0 -0.13875" group="3"/>
        <site name="r_serr_thor_p1" size="0.008" pos="0.0198312 0 -0.0857007" group="3"/>
        <site name="r_brachioceph_p1" size="0.008" pos="0.191896 0 -0.112081" group="3"/>
        <site name="r_brachioceph_shoulder_side" pos="0.28125 0 -0.325378" group="4"/>
        <site name="r_pect_desc_p1" size="0.008" pos="0.246507 0 -0.214648" group="3"/>
        <site name="r_pect_desc_shoulder_side" pos="0.251729 0 -0.341304" group="4"/>
        <site name="r_pect_asc_p1" size="0.008" pos="0.103273 0 -0.287843" group="3"/>
        <site name="r_pect_asc_shoulder_side" pos="0.102817 0 -0.256458" group="4"/>
        <site name="r_lat_dorsi_p1" size="0.008" pos="-0.0838961 0 -0.0544191" group="3"/>
        <site name="r_lat_dorsi_shoulder_side" pos="0.148042 0 -0.186976" group="4"/>
        <site name="r_supraspin_p0" size="0.008" pos="0.0959481 0 -0.0560404" group="3"/>
        <site name="r_supraspin_shoulder_side" pos="0.193924 0 -0.198721" group="4"/>
        <site name="r_delt_teres_p0" size="0.008" pos="-0.0311169 0 -0.0990353" group="3"/>
        <site name="r_delt_teres_shoulder_side" pos="0.154662 0 -0.201619" group="4"/>
        <site name="r_biceps_p0" size="0.008" pos="0.220727 0 -0.211657" group="3"/>
        <site name="r_biceps_shoulder_side" pos="0.254498 0 -0.338048" group="4"/>
        <site name="r_triceps_long_p0" size="0.008" pos="0.102052 0 -0.24921" group="3"/>
        <site name="r_triceps_long_shoulder_side" pos="0.160068 0 -0.183592" group="4"/>
        <body name="r_humerus" pos="0.18 0 -0.2775">
          <inertial pos="-0.123 0 -0.086" mass="11.22" diaginertia="0.09 0.09 0.09"/>
          <joint name="r_shoulder" range="-0.698132 0.872665" damping="1" axis="0 1 0" limited="true"/>
          <geom size="0.05 0.150083" pos="-0.123 0 -0.086" quat="0.886853 0 0.462052 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.7 0.65 0.55 1" mass="0"/>
          <geom name="r_biceps_elbow_wrap" size="0.05 0.01" pos="-0.246 0 -0.172" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
          <geom name="r_triceps_long_elbow_wrap" size="0.08 0.01" pos="-0.246 0 -0.172" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
          <geom name="r_triceps_short_elbow_wrap" size="0.08 0.01" pos="-0.246 0 -0.172" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
          <geom name="r_ecr_elbow_wrap" size="0.04 0.01" pos="-0.246 0 -0.172" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
          <site name="r_brachioceph_p2" size="0.008" pos="-0.0517191 0 -0.109373" group="3"/>
          <site name="r_pect_desc_p2" size="0.008" pos="-0.143549 0 -0.161377" group="3"/>
          <site name="r_pect_asc_p2" size="0.008" pos="-0.0205492 0 -0.0753772" group="3"/>
          <site name="r_lat_dorsi_p2" size="0.008" pos="-0.176251 0 -0.0622228" group="3"/>
          <site name="r_supraspin_p1" size="0.008" pos="0.0835809 0 -0.0147727" group="3"/>
          <site name="r_delt_teres_p1" size="0.008" pos="-0.133621 0 -0.0446182" group="3"/>
          <site name="r_biceps_p1" size="0.008" pos="-0.137819 0 -0.169573" group="3"/>
          <site name="r_biceps_elbow_side" pos="-0.18029 0 -0.126368" group="4"/>
          <site name="r_triceps_long_p1" size="0.008" pos="-0.175411 0 -0.0372319" group="3"/>
          <site name="r_triceps_long_elbow_side" pos="-0.134108 0 -0.109838" group="4"/>
          <site name="r_triceps_short_p0" size="0.008" pos="-0.102451 0 -0.0106228" group="3"/>
          <site name="r_triceps_short_elbow_side" pos="-0.134108 0 -0.109838" group="4"/>
          <site name="r_ecr_p0" size="0.008" pos="-0.107489 0 -0.160568" group="3"/>
          <site name="r_ecr_elbow_side" pos="-0.186923 0 -0.147385" group="4"/>
          <body name="r_forearm" pos="-0.246 0 -0.172">
            <inertial pos="0 0 -0.126" mass="6.79" diaginertia="0.1 0.1 0.1"/>
            <joint name="r_elbow" range="-1.22173 0.436332" damping="1" axis="0 1 0" limited="true"/>
            <geom size="0.04 0.18" pos="0 0 -0.18" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.7 0.65 0.55 1" mass="0"/>
            <geom name="r_ecr_wrist_wrap" size="0.03 0.01" pos="0 0 -0.36" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
            <geom name="r_carpal_flex_wrist_wrap" size="0.04 0.01" pos="0 0 -0.36" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
            <site name="r_biceps_p2" size="0.008" pos="0.03 0 -0.0432" group="3"/>
            <site name="r_triceps_long_p2" size="0.008" pos="-0.05 0 0.09" group="3"/>
            <site name="r_triceps_short_p1" size="0.008" pos="-0.05 0 0.09" group="3"/>
            <site name="r_ecr_p1" size="0.008" pos="0.06 0 -0.144" group="3"/>
            <site name="r_ecr_wrist_side" pos="0.0447708 0 -0.342692" group="4"/>
            <site name="r_carpal_flex_p0" size="0.008" pos="-0.06 0 -0.018" group="3"/>
            <site name="r_carpal_flex_wrist_side" pos="-0.0231505 0 -0.300334" group="4"/>
            <body name="r_fore_cannon" pos="0 0 -0.36">
              <inertial pos="0 0 -0.17072" mass="1.61" diaginertia="0.01 0.01 0.01"/>
              <joint name="r_wrist" range="-0.261799 1.74533" damping="1" axis="0 1 0" limited="true"/>
              <geom size="0.025 0.194" pos="0 0 -0.194" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.7 0.65 0.55 1" mass="0"/>
              <site name="r_ecr_p2" size="0.008" pos="0.03 0 -0.0776" group="3"/>
              <site name="r_carpal_flex_p1" size="0.008" pos="-0.05 0 -0.0194" group="3"/>
              <body name="r_fore_pastern" pos="0 0 -0.388">
                <inertial pos="0.0368 0 -0.0529" mass="0.74" diaginertia="0.001 0.001 0.001"/>
                <geom size="0.025 0.0700446" pos="0.04 0 -0.0575" quat="0.954176 0 -0.299245 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.7 0.65 0.55 1" mass="0"/>
                <body name="r_fore_hoof" pos="0.08 0 -0.115">
                  <inertial pos="0.00464 0 -0.01885" mass="1.09" diaginertia="0.001 0.001 0.001"/>
                  <geom size="0.065 0.065 0.03" pos="0.016 0 -0.035" type="box" contype="0" conaffinity="0" group="1" rgba="0.2 0.2 0.2 1" mass="0"/>
                  <geom name="RF_toe" size="0.02" pos="0.081 0 -0.045" conaffinity="0" group="2" friction="0.9" solref="0.004" rgba="0.9 0.3 0.2 1"/>
                  <geom name="RF_quarter_left" size="0.02" pos="0.031 -0.06 -0.045" conaffinity="0" group="2" friction="0.9" solref="0.004" rgba="0.9 0.3 0.2 1"/>
                  <geom name="RF_quarter_right" size="0.02" pos="0.031 0.06 -0.045" conaffinity="0" group="2" friction="0.9" solref="0.004" rgba="0.9 0.3 0.2 1"/>
                  <geom name="RF_heel_left" size="0.02" pos="-0.039 -0.045 -0.045" conaffinity="0" group="2" friction="0.9" solref="0.004" rgba="0.9 0.3 0.2 1"/>
                  <geom name="RF_heel_right" size="0.02" pos="-0.039 0.045 -0.045" conaffinity="0" group="2" friction="0.9" solref="0.004" rgba="0.9 0.3 0.2 1"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="r_thigh" pos="-0.57 -0.19 -0.07">
        <inertial pos="0.13983 0 -0.1829" mass="18.84" diaginertia="0.35 0.35 0.35"/>
        <joint name="r_hip" range="-0.872665 0.610865" damping="1" axis="0 1 0" limited="true"/>
        <geom size="0.07 0.195108" pos="0.1185 0 -0.155" quat="0.947214 0 -0.320601 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.7 0.65 0.55 1" mass="0"/>
        <geom name="r_bf_vert_knee_wrap" size="0.06 0.01" pos="0.237 0 -0.31" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
        <geom name="r_hamstring_knee_wrap" size="0.06 0.01" pos="0.237 0 -0.31" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
        <geom name="r_rect_fem_knee_wrap" size="0.07 0.01" pos="0.237 0 -0.31" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
        <geom name="r_vasti_knee_wrap" size="0.07 0.01" pos="0.237 0 -0.31" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
        <geom name="r_gastroc_knee_wrap" size="0.05 0.01" pos="0.237 0 -0.31" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
        <geom name="r_sdf_h_knee_wrap" size="0.05 0.01" pos="0.237 0 -0.31" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
        <site name="r_glut_med_p1" size="0.008" pos="-0.0871215 0 0.0316323" group="3"/>
        <site name="r_bf_vert_p1" size="0.008" pos="0.0509069 0 -0.231235" group="3"/>
        <site name="r_bf_vert_knee_side" pos="0.328013 0 -0.27946" group="4"/>
        <site name="r_hamstring_p1" size="0.008" pos="0.0708342 0 -0.191441" group="3"/>
        <site name="r_hamstring_knee_side" pos="0.184394 0 -0.229697" group="4"/>
        <site name="r_iliopsoas_p1" size="0.008" pos="0.0830829 0 -0.0592794" group="3"/>
        <site name="r_rect_fem_p1" size="0.008" pos="0.213699 0 -0.131338" group="3"/>
        <site name="r_rect_fem_knee_side" pos="0.340531 0 -0.267275" group="4"/>
        <site name="r_vasti_p0" size="0.008" pos="0.110822 0 -0.0626323" group="3"/>
        <site name="r_vasti_knee_side" pos="0.340531 0 -0.267275" group="4"/>
        <site name="r_gastroc_p0" size="0.008" pos="0.0826842 0 -0.206941" group="3"/>
        <site name="r_gastroc_knee_side" pos="0.189238 0 -0.245822" group="4"/>
        <site name="r_sdf_h_p0" size="0.008" pos="0.0747399 0 -0.213015" group="3"/>
        <site name="r_sdf_h_knee_side" pos="0.190662 0 -0.244787" group="4"/>
        <body name="r_crus" pos="0.237 0 -0.31">
          <inertial pos="-0.091339 0 -0.1137" mass="8.41" diaginertia="0.13 0.13 0.13"/>
          <joint name="r_knee" range="-0.523599 1.0472" damping="1" axis="0 1 0" limited="true"/>
          <geom size="0.045 0.192406" pos="-0.1205 0 -0.15" quat="0.943292 0 0.331964 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.7 0.65 0.55 1" mass="0"/>
          <geom name="r_gastroc_ankle_wrap" size="0.09 0.01" pos="-0.241 0 -0.3" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
          <geom name="r_sdf_h_ankle_wrap" size="0.1 0.01" pos="-0.241 0 -0.3" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
          <geom name="r_ddf_h_ankle_wrap" size="0.06 0.01" pos="-0.241 0 -0.3" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
          <geom name="r_tib_cran_ankle_wrap" size="0.05 0.01" pos="-0.241 0 -0.3" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
          <geom name="r_lde_ankle_wrap" size="0.05 0.01" pos="-0.241 0 -0.3" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
          <site name="r_bf_vert_p2" size="0.008" pos="0.022676 0 -0.0675767" group="3"/>
          <site name="r_hamstring_p2" size="0.008" pos="-0.13538 0 -0.0886861" group="3"/>
          <site name="r_rect_fem_p2" size="0.008" pos="0.030472 0 -0.0738395" group="3"/>
          <site name="r_vasti_p1" size="0.008" pos="0.030472 0 -0.0738395" group="3"/>
          <site name="r_gastroc_p1" size="0.008" pos="-0.15948 0 -0.118686" group="3"/>
          <site name="r_gastroc_ankle_side" pos="-0.14407 0 -0.193508" group="4"/>
          <site name="r_sdf_h_p1" size="0.008" pos="-0.179326 0 -0.127423" group="3"/>
          <site name="r_sdf_h_ankle_side" pos="-0.395963 0 -0.260169" group="4"/>
          <site name="r_ddf_h_p0" size="0.008" pos="-0.08718 0 -0.0286861" group="3"/>
          <site name="r_ddf_h_ankle_side" pos="-0.335176 0 -0.281377" group="4"/>
          <site name="r_tib_cran_p0" size="0.008" pos="0.00282998 0 -0.0763139" group="3"/>
          <site name="r_tib_cran_ankle_side" pos="-0.169627 0 -0.263863" group="4"/>
          <site name="r_lde_p0" size="0.008" pos="0.027496 0 -0.0615767" group="3"/>
          <site name="r_lde_ankle_side" pos="-0.162965 0 -0.282378" group="4"/>
          <body name="r_metatarsus" pos="-0.241 0 -0.3">
            <inertial pos="0.00448 0 -0.1056" mass="2.88" diaginertia="0.028 0.028 0.028"/>
            <joint name="r_ankle" range="-1.0472 0.436332" damping="1" axis="0 1 0" limited="true"/>
            <geom size="0.025 0.165148" pos="0.007 0 -0.165" quat="0.999775 0 -0.0211978 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.7 0.65 0.55 1" mass="0"/>
            <geom name="r_sdf_h_mtp_wrap" size="0.035 0.01" pos="0.014 0 -0.33" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
            <geom name="r_ddf_h_mtp_wrap" size="0.04 0.01" pos="0.014 0 -0.33" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
            <geom name="r_lde_mtp_wrap" size="0.03 0.01" pos="0.014 0 -0.33" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="4" rgba="0.3 0.3 0.9 0.3" mass="0"/>
            <site name="r_gastroc_p2" size="0.008" pos="-0.10411 0 0.0947614" group="3"/>
            <site name="r_sdf_h_p2" size="0.008" pos="-0.0429551 0 -0.167119" group="3"/>
            <site name="r_sdf_h_mtp_side" pos="-0.0412785 0 -0.33896" group="4"/>
            <site name="r_ddf_h_p1" size="0.008" pos="-0.0329641 0 -0.166695" group="3"/>
            <site name="r_ddf_h_mtp_side" pos="-0.047485 0 -0.347765" group="4"/>
            <site name="r_tib_cran_p1" size="0.008" pos="0.032773 0 -0.0647284" group="3"/>
            <site name="r_lde_p1" size="0.008" pos="0.036973 0 -0.163728" group="3"/>
            <site name="r_lde_mtp_side" pos="0.0492842 0 -0.297457" group="4"/>
            <body name="r_hind_pastern" pos="0.014 0 -0.33">
              <inertial pos="0.02795 0 -0.0473" mass="0.9" diaginertia="0.001 0.001 0.001"/>
              <geom size="0.025 0.0638847" pos="0.0325 0 -0.055" quat="0.964605 0 -0.263698 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.7 0.65 0.55 1" mass="0"/>
              <site name="r_sdf_h_p3" size="0.008" pos="0.0131722 0 -0.0812619" group="3"/>
              <body name="r_hind_hoof" pos="0.065 0 -0.11">
                <inertial pos="0.0031 0 -0.0186" mass="1" diaginertia="0.001 0.001 0.001"/>
                <geom size="0.065 0.065 0.03" pos="0.01 0 -0.03" type="box" contype="0" conaffinity="0" group="1" rgba="0.2 0.2 0.2 1" mass="0"/>
                <geom name="RH_toe" size="0.02" pos="0.075 0 -0.04" conaffinity="0" group="2" friction="0.9" solref="0.004" rgba="0.9 0.3 0.2 1"/>
                <geom name="RH_quarter_left" size="0.02" pos="0.025 -0.06 -0.04" conaffinity="0" group="2" friction="0.9" solref="0.004" rgba="0.9 0.3 0.2 1"/>
                <geom name="RH_quarter_right" size="0.02" pos="0.025 0.06 -0.04" conaffinity="0" group="2" friction="0.9" solref="0.004" rgba="0.9 0.3 0.2 1"/>
                <geom name="RH_heel_left" size="0.02" pos="-0.045 -0.045 -0.04" conaffinity="0" group="2" friction="0.9" solref="0.004" rgba="0.9 0.3 0.2 1"/>
                <geom name="RH_heel_right" size="0.02" pos="-0.045 0.045 -0.04" conaffinity="0" group="2" friction="0.9" solref="0.004" rgba="0.9 0.3 0.2 1"/>
                <site name="r_ddf_h_p2" size="0.008" pos="-0.0265918 0 -0.022932" group="3"/>
                <site name="r_lde_p2" size="0.008" pos="0.0414558 0 -0.00542404" group="3"/>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <tendon>
    <fixed name="l_sct_limit" group="5" stiffness="500" springlength="-0.436332 0.436332">
      <joint joint="l_sct" coef="1"/>
    </fixed>
    <fixed name="l_shoulder_limit" group="5" stiffness="500" springlength="-0.523599 0.698132">
      <joint joint="l_shoulder" coef="1"/>
    </fixed>
    <fixed name="l_elbow_limit" group="5" stiffness="500" springlength="-1.0472 0.261799">
      <joint joint="l_elbow" coef="1"/>
    </fixed>
    <fixed name="l_wrist_limit" group="5" stiffness="500" springlength="-0.0872665 1.5708">
      <joint joint="l_wrist" coef="1"/>
    </fixed>
    <fixed name="l_hip_limit" group="5" stiffness="500" springlength="-0.698132 0.436332">
      <joint joint="l_hip" coef="1"/>
    </fixed>
    <fixed name="l_knee_limit" group="5" stiffness="500" springlength="-0.349066 0.872665">
      <joint joint="l_knee" coef="1"/>
    </fixed>
    <fixed name="l_ankle_limit" group="5" stiffness="500" springlength="-0.872665 0.261799">
      <joint joint="l_ankle" coef="1"/>
    </fixed>
    <fixed name="r_sct_limit" group="5" stiffness="500" springlength="-0.436332 0.436332">
      <joint joint="r_sct" coef="1"/>
    </fixed>
    <fixed name="r_shoulder_limit" group="5" stiffness="500" springlength="-0.523599 0.698132">
      <joint joint="r_shoulder" coef="1"/>
    </fixed>
    <fixed name="r_elbow_limit" group="5" stiffness="500" springlength="-1.0472 0.261799">
      <joint joint="r_elbow" coef="1"/>
    </fixed>
    <fixed name="r_wrist_limit" group="5" stiffness="500" springlength="-0.0872665 1.5708">
      <joint joint="r_wrist" coef="1"/>
    </fixed>
    <fixed name="r_hip_limit" group="5" stiffness="500" springlength="-0.698132 0.436332">
      <joint joint="r_hip" coef="1"/>
    </fixed>
    <fixed name="r_knee_limit" group="5" stiffness="500" springlength="-0.349066 0.872665">
      <joint joint="r_knee" coef="1"/>
    </fixed>
    <fixed name="r_ankle_limit" group="5" stiffness="500" springlength="-0.872665 0.261799">
      <joint joint="r_ankle" coef="1"/>
    </fixed>
    <spatial name="l_glut_med" group="3" springlength="0.388771">
      <site site="l_glut_med_p0"/>
      <geom geom="l_glut_med_hip_wrap" sidesite="l_glut_med_hip_side"/>
      <site site="l_glut_med_p1"/>
    </spatial>
    <spatial name="l_bf_vert" group="3" springlength="0.845489">
      <site site="l_bf_vert_p0"/>
      <geom geom="l_bf_vert_hip_wrap" sidesite="l_bf_vert_hip_side"/>
      <site site="l_bf_vert_p1"/>
      <geom geom="l_bf_vert_knee_wrap" sidesite="l_bf_vert_knee_side"/>
      <site site="l_bf_vert_p2"/>
    </spatial>
    <spatial name="l_hamstring" group="3" springlength="0.613343">
      <site site="l_hamstring_p0"/>
      <geom geom="l_hamstring_hip_wrap" sidesite="l_hamstring_hip_side"/>
      <site site="l_hamstring_p1"/>
      <geom geom="l_hamstring_knee_wrap" sidesite="l_hamstring_knee_side"/>
      <site site="l_hamstring_p2"/>
    </spatial>
    <spatial name="l_iliopsoas" group="3" springlength="0.333132">
      <site site="l_iliopsoas_p0"/>
      <geom geom="l_iliopsoas_hip_wrap" sidesite="l_iliopsoas_hip_side"/>
      <site site="l_iliopsoas_p1"/>
    </spatial>
    <spatial name="l_rect_fem" group="3" springlength="0.522307">
      <site site="l_rect_fem_p0"/>
      <geom geom="l_rect_fem_hip_wrap" sidesite="l_rect_fem_hip_side"/>
      <site site="l_rect_fem_p1"/>
      <geom geom="l_rect_fem_knee_wrap" sidesite="l_rect_fem_knee_side"/>
      <site site="l_rect_fem_p2"/>
    </spatial>
    <spatial name="l_vasti" group="3" springlength="0.405434">
      <site site="l_vasti_p0"/>
      <geom geom="l_vasti_knee_wrap" sidesite="l_vasti_knee_side"/>
      <site site="l_vasti_p1"/>
    </spatial>
    <spatial name="l_gastroc" group="3" springlength="0.426622">
      <site site="l_gastroc_p0"/>
      <geom geom="l_gastroc_knee_wrap" sidesite="l_gastroc_knee_side"/>
      <site site="l_gastroc_p1"/>
      <geom geom="l_gastroc_ankle_wrap" sidesite="l_gastroc_ankle_side"/>
      <site site="l_gastroc_p2"/>
    </spatial>
    <spatial name="l_sdf_h" group="3" springlength="0.907798">
      <site site="l_sdf_h_p0"/>
      <geom geom="l_sdf_h_knee_wrap" sidesite="l_sdf_h_knee_side"/>
      <site site="l_sdf_h_p1"/>
      <geom geom="l_sdf_h_ankle_wrap" sidesite="l_sdf_h_ankle_side"/>
      <site site="l_sdf_h_p2"/>
      <geom geom="l_sdf_h_mtp_wrap" sidesite="l_sdf_h_mtp_side"/>
      <site site="l_sdf_h_p3"/>
    </spatial>
    <spatial name="l_ddf_h" group="3" springlength="0.836432">
      <site site="l_ddf_h_p0"/>
      <geom geom="l_ddf_h_ankle_wrap" sidesite="l_ddf_h_ankle_side"/>
      <site site="l_ddf_h_p1"/>
      <geom geom="l_ddf_h_mtp_wrap" sidesite="l_ddf_h_mtp_side"/>
      <site site="l_ddf_h_p2"/>
    </spatial>
    <spatial name="l_tib_cran" group="3" springlength="0.35739">
      <site site="l_tib_cran_p0"/>
      <geom geom="l_tib_cran_ankle_wrap" sidesite="l_tib_cran_ankle_side"/>
      <site site="l_tib_cran_p1"/>
    </spatial>
    <spatial name="l_lde" group="3" springlength="0.757841">
      <site site="l_lde_p0"/>
      <geom geom="l_lde_ankle_wrap" sidesite="l_lde_ankle_side"/>
      <site site="l_lde_p1"/>
      <geom geom="l_lde_mtp_wrap" sidesite="l_lde_mtp_side"/>
      <site site="l_lde_p2"/>
    </spatial>
    <spatial name="l_rhomboid" group="3" springlength="0.316917">
      <site site="l_rhomboid_p0"/>
      <geom geom="l_rhomboid_sct_wrap" sidesite="l_rhomboid_sct_side"/>
      <site site="l_rhomboid_p1"/>
    </spatial>
    <spatial name="l_serr_cerv" group="3" springlength="0.320198">
      <site site="l_serr_cerv_p0"/>
      <geom geom="l_serr_cerv_sct_wrap" sidesite="l_serr_cerv_sct_side"/>
      <site site="l_serr_cerv_p1"/>
    </spatial>
    <spatial name="l_serr_thor" group="3" springlength="0.319965">
      <site site="l_serr_thor_p0"/>
      <geom geom="l_serr_thor_sct_wrap" sidesite="l_serr_thor_sct_side"/>
      <site site="l_serr_thor_p1"/>
    </spatial>
    <spatial name="l_brachioceph" group="3" springlength="0.896433">
      <site site="l_brachioceph_p0"/>
      <geom geom="l_brachioceph_sct_wrap" sidesite="l_brachioceph_sct_side"/>
      <site site="l_brachioceph_p1"/>
      <geom geom="l_brachioceph_shoulder_wrap" sidesite="l_brachioceph_shoulder_side"/>
      <site site="l_brachioceph_p2"/>
    </spatial>
    <spatial name="l_pect_desc" group="3" springlength="0.506329">
      <site site="l_pect_desc_p0"/>
      <geom geom="l_pect_desc_sct_wrap" sidesite="l_pect_desc_sct_side"/>
      <site site="l_pect_desc_p1"/>
      <geom geom="l_pect_desc_shoulder_wrap" sidesite="l_pect_desc_shoulder_side"/>
      <site site="l_pect_desc_p2"/>
    </spatial>
    <spatial name="l_pect_asc" group="3" springlength="0.503272">
      <site site="l_pect_asc_p0"/>
      <geom geom="l_pect_asc_sct_wrap" sidesite="l_pect_asc_sct_side"/>
      <site site="l_pect_asc_p1"/>
      <geom geom="l_pect_asc_shoulder_wrap" sidesite="l_pect_asc_shoulder_side"/>
      <site site="l_pect_asc_p2"/>
    </spatial>
    <spatial name="l_lat_dorsi" group="3" springlength="0.834598">
      <site site="l_lat_dorsi_p0"/>
      <geom geom="l_lat_dorsi_sct_wrap" sidesite="l_lat_dorsi_sct_side"/>
      <site site="l_lat_dorsi_p1"/>
      <geom geom="l_lat_dorsi_shoulder_wrap" sidesite="l_lat_dorsi_shoulder_side"/>
      <site site="l_lat_dorsi_p2"/>
    </spatial>
    <spatial name="l_supraspin" group="3" springlength="0.289666">
      <site site="l_supraspin_p0"/>
      <geom geom="l_supraspin_shoulder_wrap" sidesite="l_supraspin_shoulder_side"/>
      <site site="l_supraspin_p1"/>
    </spatial>
    <spatial name="l_delt_teres" group="3" springlength="0.23616">
      <site site="l_delt_teres_p0"/>
      <geom geom="l_delt_teres_shoulder_wrap" sidesite="l_delt_teres_shoulder_side"/>
      <site site="l_delt_teres_p1"/>
    </spatial>
    <spatial name="l_biceps" group="3" springlength="0.427168">
      <site site="l_biceps_p0"/>
      <geom geom="l_biceps_shoulder_wrap" sidesite="l_biceps_shoulder_side"/>
      <site site="l_biceps_p1"/>
      <geom geom="l_biceps_elbow_wrap" sidesite="l_biceps_elbow_side"/>
      <site site="l_biceps_p2"/>
    </spatial>
    <spatial name="l_triceps_long" group="3" springlength="0.246071">
      <site site="l_triceps_long_p0"/>
      <geom geom="l_triceps_long_shoulder_wrap" sidesite="l_triceps_long_shoulder_side"/>
      <site site="l_triceps_long_p1"/>
      <geom geom="l_triceps_long_elbow_wrap" sidesite="l_triceps_long_elbow_side"/>
      <site site="l_triceps_long_p2"/>
    </spatial>
    <spatial name="l_triceps_short" group="3" springlength="0.206291">
      <site site="l_triceps_short_p0"/>
      <geom geom="l_triceps_short_elbow_wrap" sidesite="l_triceps_short_elbow_side"/>
      <site site="l_triceps_short_p1"/>
    </spatial>
    <spatial name="l_ecr" group="3" springlength="0.469264">
      <site site="l_ecr_p0"/>
      <geom geom="l_ecr_elbow_wrap" sidesite="l_ecr_elbow_side"/>
      <site site="l_ecr_p1"/>
      <geom geom="l_ecr_wrist_wrap" sidesite="l_ecr_wrist_side"/>
      <site site="l_ecr_p2"/>
    </spatial>
    <spatial name="l_carpal_flex" group="3" springlength="0.361538">
      <site site="l_carpal_flex_p0"/>
      <geom geom="l_carpal_flex_wrist_wrap" sidesite="l_carpal_flex_wrist_side"/>
      <site site="l_carpal_flex_p1"/>
    </spatial>
    <spatial name="r_glut_med" group="3" springlength="0.388771">
      <site site="r_glut_med_p0"/>
      <geom geom="r_glut_med_hip_wrap" sidesite="r_glut_med_hip_side"/>
      <site site="r_glut_med_p1"/>
    </spatial>
    <spatial name="r_bf_vert" group="3" springlength="0.845489">
      <site site="r_bf_vert_p0"/>
      <geom geom="r_bf_vert_hip_wrap" sidesite="r_bf_vert_hip_side"/>
      <site site="r_bf_vert_p1"/>
      <geom geom="r_bf_vert_knee_wrap" sidesite="r_bf_vert_knee_side"/>
      <site site="r_bf_vert_p2"/>
    </spatial>
    <spatial name="r_hamstring" group="3" springlength="0.613343">
      <site site="r_hamstring_p0"/>
      <geom geom="r_hamstring_hip_wrap" sidesite="r_hamstring_hip_side"/>
      <site site="r_hamstring_p1"/>
      <geom geom="r_hamstring_knee_wrap" sidesite="r_hamstring_knee_side"/>
      <site site="r_hamstring_p2"/>
    </spatial>
    <spatial name="r_iliopsoas" group="3" springlength="0.333132">
      <site site="r_iliopsoas_p0"/>
      <geom geom="r_iliopsoas_hip_wrap" sidesite="r_iliopsoas_hip_side"/>
      <site site="r_iliopsoas_p1"/>
    </spatial>
    <spatial name="r_rect_fem" group="3" springlength="0.522307">
      <site site="r_rect_fem_p0"/>
      <geom geom="r_rect_fem_hip_wrap" sidesite="r_rect_fem_hip_side"/>
      <site site="r_rect_fem_p1"/>
      <geom geom="r_rect_fem_knee_wrap" sidesite="r_rect_fem_knee_side"/>
      <site site="r_rect_fem_p2"/>
    </spatial>
    <spatial name="r_vasti" group="3" springlength="0.405434">
      <site site="r_vasti_p0"/>
      <geom geom="r_vasti_knee_wrap" sidesite="r_vasti_knee_side"/>
      <site site="r_vasti_p1"/>
    </spatial>
    <spatial name="r_gastroc" group="3" springlength="0.426622">
      <site site="r_gastroc_p0"/>
      <geom geom="r_gastroc_knee_wrap" sidesite="r_gastroc_knee_side"/>
      <site site="r_gastroc_p1"/>
      <geom geom="r_gastroc_ankle_wrap" sidesite="r_gastroc_ankle_side"/>
      <site site="r_gastroc_p2"/>
    </spatial>
    <spatial name="r_sdf_h" group="3" springlength="0.907798">
      <site site="r_sdf_h_p0"/>
      <geom geom="r_sdf_h_knee_wrap" sidesite="r_sdf_h_knee_side"/>
      <site site="r_sdf_h_p1"/>
      <geom geom="r_sdf_h_ankle_wrap" sidesite="r_sdf_h_ankle_side"/>
      <site site="r_sdf_h_p2"/>
      <geom geom="r_sdf_h_mtp_wrap" sidesite="r_sdf_h_mtp_side"/>
      <site site="r_sdf_h_p3"/>
    </spatial>
    <spatial name="r_ddf_h" group="3" springlength="0.836432">
      <site site="r_ddf_h_p0"/>
      <geom geom="r_ddf_h_ankle_wrap" sidesite="r_ddf_h_ankle_side"/>
      <site site="r_ddf_h_p1"/>
      <geom geom="r_ddf_h_mtp_wrap" sidesite="r_ddf_h_mtp_side"/>
      <site site="r_ddf_h_p2"/>
    </spatial>
    <spatial name="r_tib_cran" group="3" springlength="0.35739">
      <site site="r_tib_cran_p0"/>
      <geom geom="r_tib_cran_ankle_wrap" sidesite="r_tib_cran_ankle_side"/>
      <site site="r_tib_cran_p1"/>
    </spatial>
    <spatial name="r_lde" group="3" springlength="0.757841">
      <site site="r_lde_p0"/>
      <geom geom="r_lde_ankle_wrap" sidesite="r_lde_ankle_side"/>
      <site site="r_lde_p1"/>
      <geom geom="r_lde_mtp_wrap" sidesite="r_lde_mtp_side"/>
      <site site="r_lde_p2"/>
    </spatial>
    <spatial name="r_rhomboid" group="3" springlength="0.316917">
      <site site="r_rhomboid_p0"/>
      <geom geom="r_rhomboid_sct_wrap" sidesite="r_rhomboid_sct_side"/>
      <site site="r_rhomboid_p1"/>
    </spatial>
    <spatial name="r_serr_cerv" group="3" springlength="0.320198">
      <site site="r_serr_cerv_p0"/>
      <geom geom="r_serr_cerv_sct_wrap" sidesite="r_serr_cerv_sct_side"/>
      <site site="r_serr_cerv_p1"/>
    </spatial>
    <spatial name="r_serr_thor" group="3" springlength="0.319965">
      <site site="r_serr_thor_p0"/>
      <geom geom="r_serr_thor_sct_wrap" sidesite="r_serr_thor_sct_side"/>
      <site site="r_serr_thor_p1"/>
    </spatial>
    <spatial name="r_brachioceph" group="3" springlength="0.896433">
      <site site="r_brachioceph_p0"/>
      <geom geom="r_brachioceph_sct_wrap" sidesite="r_brachioceph_sct_side"/>
      <site site="r_brachioceph_p1"/>
      <geom geom="r_brachioceph_shoulder_wrap" sidesite="r_brachioceph_shoulder_side"/>
      <site site="r_brachioceph_p2"/>
    </spatial>
    <spatial name="r_pect_desc" group="3" springlength="0.506329">
      <site site="r_pect_desc_p0"/>
      <geom geom="r_pect_desc_sct_wrap" sidesite="r_pect_desc_sct_side"/>
      <site site="r_pect_desc_p1"/>
      <geom geom="r_pect_desc_shoulder_wrap" sidesite="r_pect_desc_shoulder_side"/>
      <site site="r_pect_desc_p2"/>
    </spatial>
    <spatial name="r_pect_asc" group="3" springlength="0.503272">
      <site site="r_pect_asc_p0"/>
      <geom geom="r_pect_asc_sct_wrap" sidesite="r_pect_asc_sct_side"/>
      <site site="r_pect_asc_p1"/>
      <geom geom="r_pect_asc_shoulder_wrap" sidesite="r_pect_asc_shoulder_side"/>
      <site site="r_pect_asc_p2"/>
    </spatial>
    <spatial name="r_lat_dorsi" group="3" springlength="0.834598">
      <site site="r_lat_dorsi_p0"/>
      <geom geom="r_lat_dorsi_sct_wrap" sidesite="r_lat_dorsi_sct_side"/>
      <site site="r_lat_dorsi_p1"/>
      <geom geom="r_lat_dorsi_shoulder_wrap" sidesite="r_lat_dorsi_shoulder_side"/>
      <site site="r_lat_dorsi_p2"/>
    </spatial>
    <spatial name="r_supraspin" group="3" springlength="0.289666">
      <site site="r_supraspin_p0"/>
      <geom geom="r_supraspin_shoulder_wrap" sidesite="r_supraspin_shoulder_side"/>
      <site site="r_supraspin_p1"/>
    </spatial>
    <spatial name="r_delt_teres" group="3" springlength="0.23616">
      <site site="r_delt_teres_p0"/>
      <geom geom="r_delt_teres_shoulder_wrap" sidesite="r_delt_teres_shoulder_side"/>
      <site site="r_delt_teres_p1"/>
    </spatial>
    <spatial name="r_biceps" group="3" springlength="0.427168">
      <site site="r_biceps_p0"/>
      <geom geom="r_biceps_shoulder_wrap" sidesite="r_biceps_shoulder_side"/>
      <site site="r_biceps_p1"/>
      <geom geom="r_biceps_elbow_wrap" sidesite="r_biceps_elbow_side"/>
      <site site="r_biceps_p2"/>
    </spatial>
    <spatial name="r_triceps_long" group="3" springlength="0.246071">
      <site site="r_triceps_long_p0"/>
      <geom geom="r_triceps_long_shoulder_wrap" sidesite="r_triceps_long_shoulder_side"/>
      <site site="r_triceps_long_p1"/>
      <geom geom="r_triceps_long_elbow_wrap" sidesite="r_triceps_long_elbow_side"/>
      <site site="r_triceps_long_p2"/>
    </spatial>
    <spatial name="r_triceps_short" group="3" springlength="0.206291">
      <site site="r_triceps_short_p0"/>
      <geom geom="r_triceps_short_elbow_wrap" sidesite="r_triceps_short_elbow_side"/>
      <site site="r_triceps_short_p1"/>
    </spatial>
    <spatial name="r_ecr" group="3" springlength="0.469264">
      <site site="r_ecr_p0"/>
      <geom geom="r_ecr_elbow_wrap" sidesite="r_ecr_elbow_side"/>
      <site site="r_ecr_p1"/>
      <geom geom="r_ecr_wrist_wrap" sidesite="r_ecr_wrist_side"/>
      <site site="r_ecr_p2"/>
    </spatial>
    <spatial name="r_carpal_flex" group="3" springlength="0.361538">
      <site site="r_carpal_flex_p0"/>
      <geom geom="r_carpal_flex_wrist_wrap" sidesite="r_carpal_flex_wrist_side"/>
      <site site="r_carpal_flex_p1"/>
    </spatial>
  </tendon>

  <actuator>
    <general name="l_glut_med" tendon="l_glut_med" ctrlrange="0 1" ctrllimited="true" lengthrange="0.35854 0.42429" dyntype="muscle" dynprm="0.0194 0.0775" gaintype="muscle" biastype="muscle" gainprm="0.75 1.25 19370.1 200 0.5 1.6 6.6 0.35 1.2" biasprm="0.75 1.25 19370.1 200 0.5 1.6 6.6 0.35 1.2"/>
    <general name="l_bf_vert" tendon="l_bf_vert" ctrlrange="0 1" ctrllimited="true" lengthrange="0.7932 0.94119" dyntype="muscle" dynprm="0.0194 0.0775" gaintype="muscle" biastype="muscle" gainprm="0.75 1.25 5844.35 200 0.5 1.6 6.6 0.35 1.2" biasprm="0.75 1.25 5844.35 200 0.5 1.6 6.6 0.35 1.2"/>
    <general name="l_hamstring" tendon="l_hamstring" ctrlrange="0 1" ctrllimited="true" lengthrange="0.4545 0.71549" dyntype="muscle" dynprm="0.0194 0.0775" gaintype="muscle" biastype="muscle" gainprm="0.75 1.25 5051.16 200 0.5 1.6 6.6 0.35 1.2" biasprm="0.75 1.25 5051.16 200 0.5 1.6 6.6 0.35 1.2"/>
    <general name="l_iliopsoas" tendon="l_iliopsoas" ctrlrange="0 1" ctrllimited="true" lengthrange="0.29319 0.36837" dyntype="muscle" dynprm="0.0194 0.0775" gaintype="muscle" biastype="muscle" gainprm="0.75 1.25 4705.69 200 0.5 1.6 6.6 0.35 1.2" biasprm="0.75 1.25 4705.69 200 0.5 1.6 6.6 0.35 1.2"/>
    <general name="l_rect_fem" tendon="l_rect_fem" ctrlrange="0 1" ctrllimited="true" lengthrange="0.45242 0.60677" dyntype="muscle" dynprm="0.0194 0.0775" gaintype="muscle" biastype="muscle" gainprm="0.75 1.25 2100.41 200 0.5 1.6 6.6 0.35 1.2" biasprm="0.75 1.25 2100.41 200 0.5 1.6 6.6 0.35 1.2"/>
    <general name="l_vasti" tendon="l_vasti" ctrlrange="0 1" ctrllimited="true" lengthrange="0.38644 0.45497" dyntype="muscle" dynprm="0.0194 0.0775" gaintype="muscle" biastype="muscle" gainprm="0.75 1.25 7227.24 200 0.5 1.6 6.6 0.35 1.2" biasprm="0.75 1.25 7227.24 200 0.5 1.6 6.6 0.35 1.2"/>
    <general name="l_gastroc" tendon="l_gastroc" ctrlrange="0 1" ctrllimited="true" lengthrange="0.40062 0.45262" dyntype="muscle" dynprm="0.0194 0.0775" gaintype="muscle" biastype="muscle" gainprm="0.5 1.5 8844.34 200 0.5 1.6 6.6 0.35 1.2" biasprm="0.5 1.5 8844.34 200 0.5 1.6 6.6 0.35 1.2"/>
    <general name="l_sdf_h" tendon="l_sdf_h" ctrlrange="0 1" ctrllimited="true" lengthrange="0.72991 1.04132" dyntype="muscle" dynprm="0.0194 0.0775" gaintype="muscle" biastype="muscle" gainprm="0.5 1.5 227.208 200 0.5 1.6 6.6 0.35 1.2" biasprm="0.5 1.5 227.208 200 0.5 1.6 6.6 0.35 1.2"/>
    <general name="l_ddf_h" tendon="l_ddf_h" ctrlrange="0 1" ctrllimited="true" lengthrange="0.79115 0.90033" dyntype="muscle" dynprm="0.0194 0.0775" gaintype="muscle" biastype="muscle" gainprm="0.5 1.5 3110.67 200 0.5 1.6 6.6 0.35 1.2" biasprm="0.5 1.5 3110.67 200 0.5 1.6 6.6 0.35 1.2"/>
    <general name="l_tib_cran" tendon="l_tib_cran" ctrlrange="0 1" ctrllimited="true" lengthrange="0.30759 0.36878" dyntype="muscle" dynprm="0.0194 0.0775" gaintype="muscle" biastype="muscle" gainprm="0.5 1.5 1429.2 200 0.5 1.6 6.6 0.35 1.2" biasprm="0.5 1.5 1429.2 200 0.5 1.6 6.6 0.35 1.2"/>
    <general name="l_lde" tendon="l_lde" ctrlrange="0 1" ctrllimited="true" lengthrange="0.61187 0.81196" dyntype="muscle" dynprm="0.0194 0.0775" gaintype="muscle" biastype="muscle" gainprm="0.5 1.5 848.675 200 0.5 1.6 6.6 0.35 1.2" biasprm="0.5 1.5 848.675 200 0.5 1.6 6.6 0.35 1.2"/>
    <general name="l_rhomboid" tendon="l_rhomboid" ctrlrange="0 1" ctrllimited="true" lengthrange="0.29059 0.34295" dyntype="muscle" dynprm="0.0194 0.0775" gaintype="muscle" biastype="muscle" gainprm="0.75 1.25 4502.57 200 0.5 1.6 6.6 0.35 1.2" biasprm="0.75 1.25 4502.57 200 0.5 1.6 6.6 0.35 1.2"/>
    <general name="l_serr_cerv" tendon="l_serr_cerv" ctrlrange="0 1" ctrllimited="true" lengthrange="0.28692 0.36094" dyntype="muscle" dynprm="0.0194 0.0775" gaintype="muscle" biastype="muscle" gainprm="0.75 1.25 4016.63 200 0.5 1.6 6.6 0.35 1.2" biasprm="0.75 1.25 4016.63 200 0.5 1.6 6.6 0.35 1.2"/>
    <general name="l_serr_thor" tendon="l_serr_thor" ctrlrange="0 1" ctrllimited="true" lengthrange="0.30127 0.34191" dyntype="muscle" dynprm="0.0194 0.0775" gaintype="muscle" biastype="muscle" gainprm="0.75 1.25 10414.7 200 0.5 1.6 6.6 0.35 1.2" biasprm="0.75 1.25 10414.7 200 0.5 1.6 6.6 0.35 1.2"/>
    <general name="l_brachioceph" tendon="l_brachioceph" ctrlrange="0 1" ctrllimited="true" lengthrange="0.83085 0.97685" dyntype="muscle" dynprm="0.0194 0.0775" gaintype="muscle" biastype="muscle" gainprm="0.75 1.25 2351.38 200 0.5 1.6 6.6 0.35 1.2" biasprm="0.75 1.25 2351.38 200 0.5 1.6 6.6 0.35 1.2"/>
    <general name="l_pect_desc" tendon="l_pect_desc" ctrlrange="0 1" ctrllimited="true" lengthrange="0.48276 0.58061" dyntype="muscle" dynprm="0.0194 0.0775" gaintype="muscle" biastype="muscle" gainprm="0.75 1.25 2228.57 200 0.5 1.6 6.6 0.35 1.2" biasprm="0.75 1.25 2228.57 200 0.5 1.6 6.6 0.35 1.2"/>
    <general name="l_pect_asc" tendon="l_pect_asc" ctrlrange="0 1" ctrllimited="true" lengthrange="0.39844 0.60067" dyntype="muscle" dynprm="0.0194 0.0775" gaintype="muscle" biastype="muscle" gainprm="0.75 1.25 2896.94 200 0.5 1.6 6.6 0.35 1.2" biasprm="0.75 1.25 2896.94 200 0.5 1.6 6.6 0.35 1.2"/>
    <general name="l_lat_dorsi" tendon="l_lat_dorsi" ctrlrange="0 1" ctrllimited="true" lengthrange="0.75084 0.907" dyntype="muscle" dynprm="0.0194 0.0775" gaintype="muscle" biastype="muscle" gainprm="0.75 1.25 1656.5 200 0.5 1.6 6.6 0.35 1.2" biasprm="0.75 1.25 1656.5 200 0.5 1.6 6.6 0.35 1.2"/>
    <general name="l_supraspin" tendon="l_supraspin" ctrlrange="0 1" ctrllimited="true" lengthrange="0.27216 0.30841" dyntype="muscle" dynprm="0.0194 0.0775" gaintype="muscle" biastype="muscle" gainprm="0.75 1.25 9446.97 200 0.5 1.6 6.6 0.35 1.2" biasprm="0.75 1.25 9446.97 200 0.5 1.6 6.6 0.35 1.2"/>
    <general name="l_delt_teres" tendon="l_delt_teres" ctrlrange="0 1" ctrllimited="true" lengthrange="0.18746 0.27356" dyntype="muscle" dynprm="0.0194 0.0775" gaintype="muscle" biastype="muscle" gainprm="0.75 1.25 2054.43 200 0.5 1.6 6.6 0.35 1.2" biasprm="0.75 1.25 2054.43 200 0.5 1.6 6.6 0.35 1.2"/>
    <general name="l_biceps" tendon="l_biceps" ctrlrange="0 1" ctrllimited="true" lengthrange="0.41167 0.44267" dyntype="muscle" dynprm="0.0194 0.0775" gaintype="muscle" biastype="muscle" gainprm="0.5 1.5 10490 200 0.5 1.6 6.6 0.35 1.2" biasprm="0.5 1.5 10490 200 0.5 1.6 6.6 0.35 1.2"/>
    <general name="l_triceps_long" tendon="l_triceps_long" ctrlrange="0 1" ctrllimited="true" lengthrange="0.21827 0.33133" dyntype="muscle" dynprm="0.0194 0.0775" gaintype="muscle" biastype="muscle" gainprm="0.75 1.25 6170.54 200 0.5 1.6 6.6 0.35 1.2" biasprm="0.75 1.25 6170.54 200 0.5 1.6 6.6 0.35 1.2"/>
    <general name="l_triceps_short" tendon="l_triceps_short" ctrlrange="0 1" ctrllimited="true" lengthrange="0.19664 0.27096" dyntype="muscle" dynprm="0.0194 0.0775" gaintype="muscle" biastype="muscle" gainprm="0.75 1.25 2008.78 200 0.5 1.6 6.6 0.35 1.2" biasprm="0.75 1.25 2008.78 200 0.5 1.6 6.6 0.35 1.2"/>
    <general name="l_ecr" tendon="l_ecr" ctrlrange="0 1" ctrllimited="true" lengthrange="0.36948 0.51279" dyntype="muscle" dynprm="0.0194 0.0775" gaintype="muscle" biastype="muscle" gainprm="0.5 1.5 1974.87 200 0.5 1.6 6.6 0.35 1.2" biasprm="0.5 1.5 1974.87 200 0.5 1.6 6.6 0.35 1.2"/>
    <general name="l_carpal_flex" tendon="l_carpal_flex" ctrlrange="0 1" ctrllimited="true" lengthrange="0.30832 0.37067" dyntype="muscle" dynprm="0.0194 0.0775" gaintype="muscle" biastype="muscle" gainprm="0.5 1.5 9241.8 200 0.5 1.6 6.6 0.35 1.2" biasprm="0.5 1.5 9241.8 200 0.5 1.6 6.6 0.35 1.2"/>
    <general name="r_glut_med" tendon="r_glut_med" ctrlrange="0 1" ctrllimited="true" lengthrange="0.35854 0.42429" dyntype="muscle" dynprm="0.0194 0.0775" gaintype="muscle" biastype="muscle" gainprm="0.75 1.25 19370.1 200 0.5 1.6 6.6 0.35 1.2" biasprm="0.75 1.25 19370.1 200 0.5 1.6 6.6 0.35 1.2"/>
    <general name="r_bf_vert" tendon="r_bf_vert" ctrlrange="0 1" ctrllimited="true" lengthrange="0.7932 0.94119" dyntype="muscle" dynprm="0.0194 0.0775" gaintype="muscle" biastype="muscle" gainprm="0.75 1.25 5844.35 200 0.5 1.6 6.6 0.35 1.2" biasprm="0.75 1.25 5844.35 200 0.5 1.6 6.6 0.35 1.2"/>
    <general name="r_hamstring" tendon="r_hamstring" ctrlrange="0 1" ctrllimited="true" lengthrange="0.4545 0.71549" dyntype="muscle" dynprm="0.0194 0.0775" gaintype="muscle" biastype="muscle" gainprm="0.75 1.25 5051.16 200 0.5 1.6 6.6 0.35 1.2" biasprm="0.75 1.25 5051.16 200 0.5 1.6 6.6 0.35 1.2"/>
    <general name="r_iliopsoas" tendon="r_iliopsoas" ctrlrange="0 1" ctrllimited="true" lengthrange="0.29319 0.36837" dyntype="muscle" dynprm="0.0194 0.0775" gaintype="muscle" biastype="muscle" gainprm="0.75 1.25 4705.69 200 0.5 1.6 6.6 0.35 1.2" biasprm="0.75 1.25 4705.69 200 0.5 1.6 6.6 0.35 1.2"/>
    <general name="r_rect_fem" tendon="r_rect_fem" ctrlrange="0 1" ctrllimited="true" lengthrange="0.45242 0.60677" dyntype="muscle" dynprm="0.0194 0.0775" gaintype="muscle" biastype="muscle" gainprm="0.75 1.25 2100.41 200 0.5 1.6 6.6 0.35 1.2" biasprm="0.75 1.25 2100.41 200 0.5 1.6 6.6 0.35 1.2"/>
    <general name="r_vasti" tendon="r_vasti" ctrlrange="0 1" ctrllimited="true" lengthrange="0.38644 0.45497" dyntype="muscle" dynprm="0.0194 0.0775" gaintype="muscle" biastype="muscle" gainprm="0.75 1.25 7227.24 200 0.5 1.6 6.6 0.35 1.2" biasprm="0.75 1.25 7227.24 200 0.5 1.6 6.6 0.35 1.2"/>
    <general name="r_gastroc" tendon="r_gastroc" ctrlrange="0 1" ctrllimited="true" lengthrange="0.40062 0.45262" dyntype="muscle" dynprm="0.0194 0.0775" gaintype="muscle" biastype="muscle" gainprm="0.5 1.5 8844.34 200 0.5 1.6 6.6 0.35 1.2" biasprm="0.5 1.5 8844.34 200 0.5 1.6 6.6 0.35 1.2"/>
    <general name="r_sdf_h" tendon="r_sdf_h" ctrlrange="0 1" ctrllimited="true" lengthrange="0.72991 1.04132" dyntype="muscle" dynprm="0.0194 0.0775" gaintype="muscle" biastype="muscle" gainprm="0.5 1.5 227.208 200 0.5 1.6 6.6 0.35 1.2" biasprm="0.5 1.5 227.208 200 0.5 1.6 6.6 0.35 1.2"/>
    <general name="r_ddf_h" tendon="r_ddf_h" ctrlrange="0 1" ctrllimited="true" lengthrange="0.79115 0.90033" dyntype="muscle" dynprm="0.0194 0.0775" gaintype="muscle" biastype="muscle" gainprm="0.5 1.5 3110.67 200 0.5 1.6 6.6 0.35 1.2" biasprm="0.5 1.5 3110.67 200 0.5 1.6 6.6 0.35 1.2"/>
    <general name="r_tib_cran" tendon="r_tib_cran" ctrlrange="0 1" ctrllimited="true" lengthrange="0.30759 0.36878" dyntype="muscle" dynprm="0.0194 0.0775" gaintype="muscle" biastype="muscle" gainprm="0.5 1.5 1429.2 200 0.5 1.6 6.6 0.35 1.2" biasprm="0.5 1.5 1429.2 200 0.5 1.6 6.6 0.35 1.2"/>
    <general name="r_lde" tendon="r_lde" ctrlrange="0 1" ctrllimited="true" lengthrange="0.61187 0.81196" dyntype="muscle" dynprm="0.0194 0.0775" gaintype="muscle" biastype="muscle" gainprm="0.5 1.5 848.675 200 0.5 1.6 6.6 0.35 1.2" biasprm="0.5 1.5 848.675 200 0.5 1.6 6.6 0.35 1.2"/>
    <general name="r_rhomboid" tendon="r_rhomboid" ctrlrange="0 1" ctrllimited="true" lengthrange="0.29059 0.34295" dyntype="muscle" dynprm="0.0194 0.0775" gaintype="muscle" biastype="muscle" gainprm="0.75 1.25 4502.57 200 0.5 1.6 6.6 0.35 1.2" biasprm="0.75 1.25 4502.57 200 0.5 1.6 6.6 0.35 1.2"/>
    <general name="r_serr_cerv" tendon="r_serr_cerv" ctrlrange="0 1" ctrllimited="true" lengthrange="0.28692 0.36094" dyntype="muscle" dynprm="0.0194 0.0775" gaintype="muscle" biastype="muscle" gainprm="0.75 1.25 4016.63 200 0.5 1.6 6.6 0.35 1.2" biasprm="0.75 1.25 4016.63 200 0.5 1.6 6.6 0.35 1.2"/>
    <general name="r_serr_thor" tendon="r_serr_thor" ctrlrange="0 1" ctrllimited="true" lengthrange="0.30127 0.34191" dyntype="muscle" dynprm="0.0194 0.0775" gaintype="muscle" biastype="muscle" gainprm="0.75 1.25 10414.7 200 0.5 1.6 6.6 0.35 1.2" biasprm="0.75 1.25 10414.7 200 0.5 1.6 6.6 0.35 1.2"/>
    <general name="r_brachioceph" tendon="r_brachioceph" ctrlrange="0 1" ctrllimited="true" lengthrange="0.83085 0.97685" dyntype="muscle" dynprm="0.0194 0.0775" gaintype="muscle" biastype="muscle" gainprm="0.75 1.25 2351.38 200 0.5 1.6 6.6 0.35 1.2" biasprm="0.75 1.25 2351.38 200 0.5 1.6 6.6 0.35 1.2"/>
    <general name="r_pect_desc" tendon="r_pect_desc" ctrlrange="0 1" ctrllimited="true" lengthrange="0.48276 0.58061" dyntype="muscle" dynprm="0.0194 0.0775" gaintype="muscle" biastype="muscle" gainprm="0.75 1.25 2228.57 200 0.5 1.6 6.6 0.35 1.2" biasprm="0.75 1.25 2228.57 200 0.5 1.6 6.6 0.35 1.2"/>
    <general name="r_pect_asc" tendon="r_pect_asc" ctrlrange="0 1" ctrllimited="true" lengthrange="0.39844 0.60067" dyntype="muscle" dynprm="0.0194 0.0775" gaintype="muscle" biastype="muscle" gainprm="0.75 1.25 2896.94 200 0.5 1.6 6.6 0.35 1.2" biasprm="0.75 1.25 2896.94 200 0.5 1.6 6.6 0.35 1.2"/>
    <general name="r_lat_dorsi" tendon="r_lat_dorsi" ctrlrange="0 1" ctrllimited="true" lengthrange="0.75084 0.907" dyntype="muscle" dynprm="0.0194 0.0775" gaintype="muscle" biastype="muscle" gainprm="0.75 1.25 1656.5 200 0.5 1.6 6.6 0.35 1.2" biasprm="0.75 1.25 1656.5 200 0.5 1.6 6.6 0.35 1.2"/>
    <general name="r_supraspin" tendon="r_supraspin" ctrlrange="0 1" ctrllimited="true" lengthrange="0.27216 0.30841" dyntype="muscle" dynprm="0.0194 0.0775" gaintype="muscle" biastype="muscle" gainprm="0.75 1.25 9446.97 200 0.5 1.6 6.6 0.35 1.2" biasprm="0.75 1.25 9446.97 200 0.5 1.6 6.6 0.35 1.2"/>
    <general name="r_delt_teres" tendon="r_delt_teres" ctrlrange="0 1" ctrllimited="true" lengthrange="0.18746 0.27356" dyntype="muscle" dynprm="0.0194 0.0775" gaintype="muscle" biastype="muscle" gainprm="0.75 1.25 2054.43 200 0.5 1.6 6.6 0.35 1.2" biasprm="0.75 1.25 2054.43 200 0.5 1.6 6.6 0.35 1.2"/>
    <general name="r_biceps" tendon="r_biceps" ctrlrange="0 1" ctrllimited="true" lengthrange="0.41167 0.44267" dyntype="muscle" dynprm="0.0194 0.0775" gaintype="muscle" biastype="muscle" gainprm="0.5 1.5 10490 200 0.5 1.6 6.6 0.35 1.2" biasprm="0.5 1.5 10490 200 0.5 1.6 6.6 0.35 1.2"/>
    <general name="r_triceps_long" tendon="r_triceps_long" ctrlrange="0 1" ctrllimited="true" lengthrange="0.21827 0.33133" dyntype="muscle" dynprm="0.0194 0.0775" gaintype="muscle" biastype="muscle" gainprm="0.75 1.25 6170.54 200 0.5 1.6 6.6 0.35 1.2" biasprm="0.75 1.25 6170.54 200 0.5 1.6 6.6 0.35 1.2"/>
    <general name="r_triceps_short" tendon="r_triceps_short" ctrlrange="0 1" ctrllimited="true" lengthrange="0.19664 0.27096" dyntype="muscle" dynprm="0.0194 0.0775" gaintype="muscle" biastype="muscle" gainprm="0.75 1.25 2008.78 200 0.5 1.6 6.6 0.35 1.2" biasprm="0.75 1.25 2008.78 200 0.5 1.6 6.6 0.35 1.2"/>
    <general name="r_ecr" tendon="r_ecr" ctrlrange="0 1" ctrllimited="true" lengthrange="0.36948 0.51279" dyntype="muscle" dynprm="0.0194 0.0775" gaintype="muscle" biastype="muscle" gainprm="0.5 1.5 1974.87 200 0.5 1.6 6.6 0.35 1.2" biasprm="0.5 1.5 1974.87 200 0.5 1.6 6.6 0.35 1.2"/>
    <general name="r_carpal_flex" tendon="r_carpal_flex" ctrlrange="0 1" ctrllimited="true" lengthrange="0.30832 0.37067" dyntype="muscle" dynprm="0.0194 0.0775" gaintype="muscle" biastype="muscle" gainprm="0.5 1.5 9241.8 200 0.5 1.6 6.6 0.35 1.2" biasprm="0.5 1.5 9241.8 200 0.5 1.6 6.6 0.35 1.2"/>
  </actuator>

  <sensor>

    <actuatorpos actuator="l_glut_med" name="l_glut_med_len_delayed" nsample="20" interp="linear" delay="0.0175"/>

    <actuatorpos actuator="l_bf_vert" name="l_bf_vert_len_delayed" nsample="30" interp="linear" delay="0.0275"/>

    <actuatorpos actuator="l_hamstring" name="l_hamstring_len_delayed" nsample="30" interp="linear" delay="0.0275"/>

    <actuatorpos actuator="l_iliopsoas" name="l_iliopsoas_len_delayed" nsample="20" interp="linear" delay="0.0175"/>

    <actuatorpos actuator="l_rect_fem" name="l_rect_fem_len_delayed" nsample="30" interp="linear" delay="0.0275"/>

    <actuatorpos actuator="l_vasti" name="l_vasti_len_delayed" nsample="30" interp="linear" delay="0.0275"/>

    <actuatorpos actuator="l_gastroc" name="l_gastroc_len_delayed" nsample="45" interp="linear" delay="0.0425"/>

    <actuatorpos actuator="l_sdf_h" name="l_sdf_h_len_delayed" nsample="45" interp="linear" delay="0.0425"/>

    <actuatorpos actuator="l_ddf_h" name="l_ddf_h_len_delayed" nsample="45" interp="linear" delay="0.0425"/>

    <actuatorpos actuator="l_tib_cran" name="l_tib_cran_len_delayed" nsample="45" interp="linear" delay="0.0425"/>

    <actuatorpos actuator="l_lde" name="l_lde_len_delayed" nsample="45" interp="linear" delay="0.0425"/>

    <actuatorpos actuator="l_rhomboid" name="l_rhomboid_len_delayed" nsample="20" interp="linear" delay="0.0175"/>

    <actuatorpos actuator="l_serr_cerv" name="l_serr_cerv_len_delayed" nsample="20" interp="linear" delay="0.0175"/>

    <actuatorpos actuator="l_serr_thor" name="l_serr_thor_len_delayed" nsample="20" interp="linear" delay="0.0175"/>

    <actuatorpos actuator="l_brachioceph" name="l_brachioceph_len_delayed" nsample="20" interp="linear" delay="0.0175"/>

    <actuatorpos actuator="l_pect_desc" name="l_pect_desc_len_delayed" nsample="20" interp="linear" delay="0.0175"/>

    <actuatorpos actuator="l_pect_asc" name="l_pect_asc_len_delayed" nsample="20" interp="linear" delay="0.0175"/>

    <actuatorpos actuator="l_lat_dorsi" name="l_lat_dorsi_len_delayed" nsample="20" interp="linear" delay="0.0175"/>

    <actuatorpos actuator="l_supraspin" name="l_supraspin_len_delayed" nsample="20" interp="linear" delay="0.0175"/>

    <actuatorpos actuator="l_delt_teres" name="l_delt_teres_len_delayed" nsample="20" interp="linear" delay="0.0175"/>

    <actuatorpos actuator="l_biceps" name="l_biceps_len_delayed" nsample="30" interp="linear" delay="0.0275"/>

    <actuatorpos actuator="l_triceps_long" name="l_triceps_long_len_delayed" nsample="30" interp="linear" delay="0.0275"/>

    <actuatorpos actuator="l_triceps_short" name="l_triceps_short_len_delayed" nsample="30" interp="linear" delay="0.0275"/>

    <actuatorpos actuator="l_ecr" name="l_ecr_len_delayed" nsample="45" interp="linear" delay="0.0425"/>

    <actuatorpos actuator="l_carpal_flex" name="l_carpal_flex_len_delayed" nsample="45" interp="linear" delay="0.0425"/>

    <actuatorpos actuator="r_glut_med" name="r_glut_med_len_delayed" nsample="20" interp="linear" delay="0.0175"/>

    <actuatorpos actuator="r_bf_vert" name="r_bf_vert_len_delayed" nsample="30" interp="linear" delay="0.0275"/>

    <actuatorpos actuator="r_hamstring" name="r_hamstring_len_delayed" nsample="30" interp="linear" delay="0.0275"/>

    <actuatorpos actuator="r_iliopsoas" name="r_iliopsoas_len_delayed" nsample="20" interp="linear" delay="0.0175"/>

    <actuatorpos actuator="r_rect_fem" name="r_rect_fem_len_delayed" nsample="30" interp="linear" delay="0.0275"/>

    <actuatorpos actuator="r_vasti" name="r_vasti_len_delayed" nsample="30" interp="linear" delay="0.0275"/>

    <actuatorpos actuator="r_gastroc" name="r_gastroc_len_delayed" nsample="45" interp="linear" delay="0.0425"/>

    <actuatorpos actuator="r_sdf_h" name="r_sdf_h_len_delayed" nsample="45" interp="linear" delay="0.0425"/>

    <actuatorpos actuator="r_ddf_h" name="r_ddf_h_len_delayed" nsample="45" interp="linear" delay="0.0425"/>

    <actuatorpos actuator="r_tib_cran" name="r_tib_cran_len_delayed" nsample="45" interp="linear" delay="0.0425"/>

    <actuatorpos actuator="r_lde" name="r_lde_len_delayed" nsample="45" interp="linear" delay="0.0425"/>

    <actuatorpos actuator="r_rhomboid" name="r_rhomboid_len_delayed" nsample="20" interp="linear" delay="0.0175"/>

    <actuatorpos actuator="r_serr_cerv" name="r_serr_cerv_len_delayed" nsample="20" interp="linear" delay="0.0175"/>

    <actuatorpos actuator="r_serr_thor" name="r_serr_thor_len_delayed" nsample="20" interp="linear" delay="0.0175"/>

    <actuatorpos actuator="r_brachioceph" name="r_brachioceph_len_delayed" nsample="20" interp="linear" delay="0.0175"/>

    <actuatorpos actuator="r_pect_desc" name="r_pect_desc_len_delayed" nsample="20" interp="linear" delay="0.0175"/>

    <actuatorpos actuator="r_pect_asc" name="r_pect_asc_len_delayed" nsample="20" interp="linear" delay="0.0175"/>

    <actuatorpos actuator="r_lat_dorsi" name="r_lat_dorsi_len_delayed" nsample="20" interp="linear" delay="0.0175"/>

    <actuatorpos actuator="r_supraspin" name="r_supraspin_len_delayed" nsample="20" interp="linear" delay="0.0175"/>

    <actuatorpos actuator="r_delt_teres" name="r_delt_teres_len_delayed" nsample="20" interp="linear" delay="0.0175"/>

    <actuatorpos actuator="r_biceps" name="r_biceps_len_delayed" nsample="30" interp="linear" delay="0.0275"/>

    <actuatorpos actuator="r_triceps_long" name="r_triceps_long_len_delayed" nsample="30" interp="linear" delay="0.0275"/>

    <actuatorpos actuator="r_triceps_short" name="r_triceps_short_len_delayed" nsample="30" interp="linear" delay="0.0275"/>

    <actuatorpos actuator="r_ecr" name="r_ecr_len_delayed" nsample="45" interp="linear" delay="0.0425"/>

    <actuatorpos actuator="r_carpal_flex" name="r_carpal_flex_len_delayed" nsample="45" interp="linear" delay="0.0425"/>

    <actuatorfrc actuator="l_glut_med" name="l_glut_med_frc_delayed" nsample="20" interp="linear" delay="0.0175"/>

    <actuatorfrc actuator="l_bf_vert" name="l_bf_vert_frc_delayed" nsample="30" interp="linear" delay="0.0275"/>

    <actuatorfrc actuator="l_hamstring" name="l_hamstring_frc_delayed" nsample="30" interp="linear" delay="0.0275"/>

    <actuatorfrc actuator="l_iliopsoas" name="l_iliopsoas_frc_delayed" nsample="20" interp="linear" delay="0.0175"/>

    <actuatorfrc actuator="l_rect_fem" name="l_rect_fem_frc_delayed" nsample="30" interp="linear" delay="0.0275"/>

    <actuatorfrc actuator="l_vasti" name="l_vasti_frc_delayed" nsample="30" interp="linear" delay="0.0275"/>

    <actuatorfrc actuator="l_gastroc" name="l_gastroc_frc_delayed" nsample="45" interp="linear" delay="0.0425"/>

    <actuatorfrc actuator="l_sdf_h" name="l_sdf_h_frc_delayed" nsample="45" interp="linear" delay="0.0425"/>

    <actuatorfrc actuator="l_ddf_h" name="l_ddf_h_frc_delayed" nsample="45" interp="linear" delay="0.0425"/>

    <actuatorfrc actuator="l_tib_cran" name="l_tib_cran_frc_delayed" nsample="45" interp="linear" delay="0.0425"/>

    <actuatorfrc actuator="l_lde" name="l_lde_frc_delayed" nsample="45" interp="linear" delay="0.0425"/>

    <actuatorfrc actuator="l_rhomboid" name="l_rhomboid_frc_delayed" nsample="20" interp="linear" delay="0.0175"/>

    <actuatorfrc actuator="l_serr_cerv" name="l_serr_cerv_frc_delayed" nsample="20" interp="linear" delay="0.0175"/>

    <actuatorfrc actuator="l_serr_thor" name="l_serr_thor_frc_delayed" nsample="20" interp="linear" delay="0.0175"/>

    <actuatorfrc actuator="l_brachioceph" name="l_brachioceph_frc_delayed" nsample="20" interp="linear" delay="0.0175"/>

    <actuatorfrc actuator="l_pect_desc" name="l_pect_desc_frc_delayed" nsample="20" interp="linear" delay="0.0175"/>

    <actuatorfrc actuator="l_pect_asc" name="l_pect_asc_frc_delayed" nsample="20" interp="linear" delay="0.0175"/>

    <actuatorfrc actuator="l_lat_dorsi" name="l_lat_dorsi_frc_delayed" nsample="20" interp="linear" delay="0.0175"/>

    <actuatorfrc actuator="l_supraspin" name="l_supraspin_frc_delayed" nsample="20" interp="linear" delay="0.0175"/>

    <actuatorfrc actuator="l_delt_teres" name="l_delt_teres_frc_delayed" nsample="20" interp="linear" delay="0.0175"/>

    <actuatorfrc actuator="l_biceps" name="l_biceps_frc_delayed" nsample="30" interp="linear" delay="0.0275"/>

    <actuatorfrc actuator="l_triceps_long" name="l_triceps_long_frc_delayed" nsample="30" interp="linear" delay="0.0275"/>

    <actuatorfrc actuator="l_triceps_short" name="l_triceps_short_frc_delayed" nsample="30" interp="linear" delay="0.0275"/>

    <actuatorfrc actuator="l_ecr" name="l_ecr_frc_delayed" nsample="45" interp="linear" delay="0.0425"/>

    <actuatorfrc actuator="l_carpal_flex" name="l_carpal_flex_frc_delayed" nsample="45" interp="linear" delay="0.0425"/>

    <actuatorfrc actuator="r_glut_med" name="r_glut_med_frc_delayed" nsample="20" interp="linear" delay="0.0175"/>

    <actuatorfrc actuator="r_bf_vert" name="r_bf_vert_frc_delayed" nsample="30" interp="linear" delay="0.0275"/>

    <actuatorfrc actuator="r_hamstring" name="r_hamstring_frc_delayed" nsample="30" interp="linear" delay="0.0275"/>

    <actuatorfrc actuator="r_iliopsoas" name="r_iliopsoas_frc_delayed" nsample="20" interp="linear" delay="0.0175"/>

    <actuatorfrc actuator="r_rect_fem" name="r_rect_fem_frc_delayed" nsample="30" interp="linear" delay="0.0275"/>

    <actuatorfrc actuator="r_vasti" name="r_vasti_frc_delayed" nsample="30" interp="linear" delay="0.0275"/>

    <actuatorfrc actuator="r_gastroc" name="r_gastroc_frc_delayed" nsample="45" interp="linear" delay="0.0425"/>

    <actuatorfrc actuator="r_sdf_h" name="r_sdf_h_frc_delayed" nsample="45" interp="linear" delay="0.0425"/>

    <actuatorfrc actuator="r_ddf_h" name="r_ddf_h_frc_delayed" nsample="45" interp="linear" delay="0.0425"/>

    <actuatorfrc actuator="r_tib_cran" name="r_tib_cran_frc_delayed" nsample="45" interp="linear" delay="0.0425"/>

    <actuatorfrc actuator="r_lde" name="r_lde_frc_delayed" nsample="45" interp="linear" delay="0.0425"/>

    <actuatorfrc actuator="r_rhomboid" name="r_rhomboid_frc_delayed" nsample="20" interp="linear" delay="0.0175"/>

    <actuatorfrc actuator="r_serr_cerv" name="r_serr_cerv_frc_delayed" nsample="20" interp="linear" delay="0.0175"/>

    <actuatorfrc actuator="r_serr_thor" name="r_serr_thor_frc_delayed" nsample="20" interp="linear" delay="0.0175"/>

    <actuatorfrc actuator="r_brachioceph" name="r_brachioceph_frc_delayed" nsample="20" interp="linear" delay="0.0175"/>

    <actuatorfrc actuator="r_pect_desc" name="r_pect_desc_frc_delayed" nsample="20" interp="linear" delay="0.0175"/>

    <actuatorfrc actuator="r_pect_asc" name="r_pect_asc_frc_delayed" nsample="20" interp="linear" delay="0.0175"/>

    <actuatorfrc actuator="r_lat_dorsi" name="r_lat_dorsi_frc_delayed" nsample="20" interp="linear" delay="0.0175"/>

    <actuatorfrc actuator="r_supraspin" name="r_supraspin_frc_delayed" nsample="20" interp="linear" delay="0.0175"/>

    <actuatorfrc actuator="r_delt_teres" name="r_delt_teres_frc_delayed" nsample="20" interp="linear" delay="0.0175"/>

    <actuatorfrc actuator="r_biceps" name="r_biceps_frc_delayed" nsample="30" interp="linear" delay="0.0275"/>

    <actuatorfrc actuator="r_triceps_long" name="r_triceps_long_frc_delayed" nsample="30" interp="linear" delay="0.0275"/>

    <actuatorfrc actuator="r_triceps_short" name="r_triceps_short_frc_delayed" nsample="30" interp="linear" delay="0.0275"/>

    <actuatorfrc actuator="r_ecr" name="r_ecr_frc_delayed" nsample="45" interp="linear" delay="0.0425"/>

    <actuatorfrc actuator="r_carpal_flex" name="r_carpal_flex_frc_delayed" nsample="45" interp="linear" delay="0.0425"/>
    <contact subtree1="world" body2="l_fore_hoof" data="force" reduce="netforce" name="LF_grf"/>
    <contact subtree1="world" body2="l_hind_hoof" data="force" reduce="netforce" name="LH_grf"/>
    <contact subtree1="world" body2="r_fore_hoof" data="force" reduce="netforce" name="RF_grf"/>
    <contact subtree1="world" body2="r_hind_hoof" data="force" reduce="netforce" name="RH_grf"/>
    <subtreecom body="torso" name="com"/>
  </sensor>

  <keyframe>
    <key name="stand" qpos="0 -1.6e-05 5e-06 0 0 0 0 0 0 0 0 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
