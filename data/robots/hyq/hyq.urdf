<?xml version="1.0"?>
<!--
  HyQ (IIT hydraulic quadruped), written by hand for acyclic from the figures of
  Gepetto/example-robot-data (robots/hyq_description/robots/hyq_no_sensors.urdf, the "ERD" model,
  HEAD 39aa943); "FACTS 1.n" names the section of the facts sheet, kept with the project's test
  data, that collects them:
  - joint origins, rpy, axes (local z), limits, effort 150, velocity 12, damping 0.1: FACTS 1.2.
  - link masses, COMs and inertias: FACTS 1.4 (total 86.77 kg).
  - collision geometry: FACTS 1.5 (foot sphere r 0.02175; shank cylinder r 0.02 along the lowerleg x
    axis), except that the shank cylinder stops where the foot sphere begins (length 0.346 - 0.02175 =
    0.32425, centred 0.162125) instead of reaching the foot centre: ERD's cylinder overlaps the sphere,
    so with the shank inclined by more than ~45 deg its rim reaches the ground beside the contact and
    every such stance would count as a shank collision although only the foot touches; the trunk box and the thigh cylinders are primitives sized here from the
    visual-mesh bounds of FACTS 1.5, kept clear of the legs (trunk 0.90 x 0.30 x 0.20; thigh r 0.04).
  - fixed frames: base_link (dummy root, merged into the trunk), trunk_imu (FACTS 1.2 / 1.4), *_foot.
-->
<robot name="hyq">
  <!-- dummy root link without inertia or geometry, as in ERD -->
  <link name="base_link"/>
  <joint name="floating_base" type="fixed">
    <parent link="base_link"/>
    <child link="trunk"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="trunk">
    <inertial>
      <origin xyz="0.056 0.0215 0.00358" rpy="0 0 0"/>
      <mass value="60.96"/>
      <inertia ixx="1.5725937" ixy="0.028375" ixz="-0.203139" iyy="8.5015928" iyz="-0.004462" izz="9.1954911"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.9 0.3 0.2"/></geometry>
    </collision>
  </link>
  <joint name="trunk_imu_joint" type="fixed">
    <parent link="trunk"/>
    <child link="trunk_imu"/>
    <origin xyz="0.29 0 0.0999214" rpy="0 -3.141592654 0"/>
  </joint>
  <link name="trunk_imu">
    <inertial>
      <origin xyz="-0.0002 0.0001 0.0011" rpy="0 0 0"/>
      <mass value="0.018"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <!-- leg lf -->
  <joint name="lf_haa_joint" type="revolute">
    <parent link="trunk"/>
    <child link="lf_hipassembly"/>
    <origin xyz="0.3735 0.207 0" rpy="0 1.570796327 3.141592654"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.2217305" upper="0.4363323" effort="150" velocity="12"/>
    <dynamics damping="0.1"/>
  </joint>
  <link name="lf_hipassembly">
    <inertial>
      <origin xyz="0.04263 0 0.16931" rpy="0 0 0"/>
      <mass value="2.93"/>
      <inertia ixx="0.05071" ixy="-4e-05" ixz="-0.00159" iyy="0.05486" iyz="-5e-05" izz="0.00571"/>
    </inertial>
  </link>
  <joint name="lf_hfe_joint" type="revolute">
    <parent link="lf_hipassembly"/>
    <child link="lf_upperleg"/>
    <origin xyz="0.08 0 0" rpy="1.570796327 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.8726646" upper="1.2217305" effort="150" velocity="12"/>
    <dynamics damping="0.1"/>
  </joint>
  <link name="lf_upperleg">
    <inertial>
      <origin xyz="0.15074 -0.02625 0" rpy="0 0 0"/>
      <mass value="2.638"/>
      <inertia ixx="0.00368" ixy="-0.00302" ixz="0.0001" iyy="0.02719" iyz="2e-05" izz="0.02811"/>
    </inertial>
    <collision>
      <origin xyz="0.175 0 0" rpy="0 1.570796327 0"/>
      <geometry><cylinder radius="0.04" length="0.3"/></geometry>
    </collision>
  </link>
  <joint name="lf_kfe_joint" type="revolute">
    <parent link="lf_upperleg"/>
    <child link="lf_lowerleg"/>
    <origin xyz="0.35 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.443461" upper="-0.3490659" effort="150" velocity="12"/>
    <dynamics damping="0.1"/>
  </joint>
  <link name="lf_lowerleg">
    <inertial>
      <origin xyz="0.1254 4e-05 -0.0001" rpy="0 0 0"/>
      <mass value="0.881"/>
      <inertia ixx="0.00047" ixy="6e-05" ixz="-1e-05" iyy="0.01256" iyz="0" izz="0.01233"/>
    </inertial>
    <collision>
      <origin xyz="0.162125 0 0" rpy="0 1.570796327 0"/>
      <geometry><cylinder radius="0.02" length="0.32425"/></geometry>
    </collision>
  </link>
  <joint name="lf_foot_joint" type="fixed">
    <parent link="lf_lowerleg"/>
    <child link="lf_foot"/>
    <origin xyz="0.346 0 0" rpy="1.570796327 0 -1.570796327"/>
  </joint>
  <link name="lf_foot">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1e-06"/>
      <inertia ixx="1e-06" ixy="0" ixz="0" iyy="1e-06" iyz="0" izz="1e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.02175"/></geometry>
    </collision>
  </link>
  <!-- leg rf -->
  <joint name="rf_haa_joint" type="revolute">
    <parent link="trunk"/>
    <child link="rf_hipassembly"/>
    <origin xyz="0.3735 -0.207 0" rpy="0 1.570796327 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.2217305" upper="0.4363323" effort="150" velocity="12"/>
    <dynamics damping="0.1"/>
  </joint>
  <link name="rf_hipassembly">
    <inertial>
      <origin xyz="0.04263 0 -0.16931" rpy="0 0 0"/>
      <mass value="2.93"/>
      <inertia ixx="0.05071" ixy="4e-05" ixz="0.00159" iyy="0.05486" iyz="-5e-05" izz="0.00571"/>
    </inertial>
  </link>
  <joint name="rf_hfe_joint" type="revolute">
    <parent link="rf_hipassembly"/>
    <child link="rf_upperleg"/>
    <origin xyz="0.08 0 0" rpy="-1.570796327 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.8726646" upper="1.2217305" effort="150" velocity="12"/>
    <dynamics damping="0.1"/>
  </joint>
  <link name="rf_upperleg">
    <inertial>
      <origin xyz="0.15074 -0.02625 0" rpy="0 0 0"/>
      <mass value="2.638"/>
      <inertia ixx="0.00368" ixy="-0.00302" ixz="0.0001" iyy="0.02719" iyz="2e-05" izz="0.02811"/>
    </inertial>
    <collision>
      <origin xyz="0.175 0 0" rpy="0 1.570796327 0"/>
      <geometry><cylinder radius="0.04" length="0.3"/></geometry>
    </collision>
  </link>
  <joint name="rf_kfe_joint" type="revolute">
    <parent link="rf_upperleg"/>
    <child link="rf_lowerleg"/>
    <origin xyz="0.35 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.443461" upper="-0.3490659" effort="150" velocity="12"/>
    <dynamics damping="0.1"/>
  </joint>
  <link name="rf_lowerleg">
    <inertial>
      <origin xyz="0.1254 4e-05 -0.0001" rpy="0 0 0"/>
      <mass value="0.881"/>
      <inertia ixx="0.00047" ixy="6e-05" ixz="-1e-05" iyy="0.01256" iyz="0" izz="0.01233"/>
    </inertial>
    <collision>
      <origin xyz="0.162125 0 0" rpy="0 1.570796327 0"/>
      <geometry><cylinder radius="0.02" length="0.32425"/></geometry>
    </collision>
  </link>
  <joint name="rf_foot_joint" type="fixed">
    <parent link="rf_lowerleg"/>
    <child link="rf_foot"/>
    <origin xyz="0.346 0 0" rpy="1.570796327 0 -1.570796327"/>
  </joint>
  <link name="rf_foot">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1e-06"/>
      <inertia ixx="1e-06" ixy="0" ixz="0" iyy="1e-06" iyz="0" izz="1e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.02175"/></geometry>
    </collision>
  </link>
  <!-- leg lh -->
  <joint name="lh_haa_joint" type="revolute">
    <parent link="trunk"/>
    <child link="lh_hipassembly"/>
    <origin xyz="-0.3735 0.207 0" rpy="0 1.570796327 3.141592654"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.2217305" upper="0.4363323" effort="150" velocity="12"/>
    <dynamics damping="0.1"/>
  </joint>
  <link name="lh_hipassembly">
    <inertial>
      <origin xyz="0.04263 0 -0.16931" rpy="0 0 0"/>
      <mass value="2.93"/>
      <inertia ixx="0.05071" ixy="4e-05" ixz="0.00159" iyy="0.05486" iyz="-5e-05" izz="0.00571"/>
    </inertial>
  </link>
  <joint name="lh_hfe_joint" type="revolute">
    <parent link="lh_hipassembly"/>
    <child link="lh_upperleg"/>
    <origin xyz="0.08 0 0" rpy="1.570796327 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.2217305" upper="0.8726646" effort="150" velocity="12"/>
    <dynamics damping="0.1"/>
  </joint>
  <link name="lh_upperleg">
    <inertial>
      <origin xyz="0.15074 0.02625 0" rpy="0 0 0"/>
      <mass value="2.638"/>
      <inertia ixx="0.00368" ixy="0.00302" ixz="-0.0001" iyy="0.02719" iyz="2e-05" izz="0.02811"/>
    </inertial>
    <collision>
      <origin xyz="0.175 0 0" rpy="0 1.570796327 0"/>
      <geometry><cylinder radius="0.04" length="0.3"/></geometry>
    </collision>
  </link>
  <joint name="lh_kfe_joint" type="revolute">
    <parent link="lh_upperleg"/>
    <child link="lh_lowerleg"/>
    <origin xyz="0.35 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.3490659" upper="2.443461" effort="150" velocity="12"/>
    <dynamics damping="0.1"/>
  </joint>
  <link name="lh_lowerleg">
    <inertial>
      <origin xyz="0.1254 -4e-05 0.0001" rpy="0 0 0"/>
      <mass value="0.881"/>
      <inertia ixx="0.00047" ixy="-6e-05" ixz="1e-05" iyy="0.01256" iyz="0" izz="0.01233"/>
    </inertial>
    <collision>
      <origin xyz="0.162125 0 0" rpy="0 1.570796327 0"/>
      <geometry><cylinder radius="0.02" length="0.32425"/></geometry>
    </collision>
  </link>
  <joint name="lh_foot_joint" type="fixed">
    <parent link="lh_lowerleg"/>
    <child link="lh_foot"/>
    <origin xyz="0.346 0 0" rpy="1.570796327 0 -1.570796327"/>
  </joint>
  <link name="lh_foot">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1e-06"/>
      <inertia ixx="1e-06" ixy="0" ixz="0" iyy="1e-06" iyz="0" izz="1e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.02175"/></geometry>
    </collision>
  </link>
  <!-- leg rh -->
  <joint name="rh_haa_joint" type="revolute">
    <parent link="trunk"/>
    <child link="rh_hipassembly"/>
    <origin xyz="-0.3735 -0.207 0" rpy="0 1.570796327 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.2217305" upper="0.4363323" effort="150" velocity="12"/>
    <dynamics damping="0.1"/>
  </joint>
  <link name="rh_hipassembly">
    <inertial>
      <origin xyz="0.04263 0 0.16931" rpy="0 0 0"/>
      <mass value="2.93"/>
      <inertia ixx="0.05071" ixy="-4e-05" ixz="-0.00159" iyy="0.05486" iyz="-5e-05" izz="0.00571"/>
    </inertial>
  </link>
  <joint name="rh_hfe_joint" type="revolute">
    <parent link="rh_hipassembly"/>
    <child link="rh_upperleg"/>
    <origin xyz="0.08 0 0" rpy="-1.570796327 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.2217305" upper="0.8726646" effort="150" velocity="12"/>
    <dynamics damping="0.1"/>
  </joint>
  <link name="rh_upperleg">
    <inertial>
      <origin xyz="0.15074 0.02625 0" rpy="0 0 0"/>
      <mass value="2.638"/>
      <inertia ixx="0.00368" ixy="0.00302" ixz="-0.0001" iyy="0.02719" iyz="2e-05" izz="0.02811"/>
    </inertial>
    <collision>
      <origin xyz="0.175 0 0" rpy="0 1.570796327 0"/>
      <geometry><cylinder radius="0.04" length="0.3"/></geometry>
    </collision>
  </link>
  <joint name="rh_kfe_joint" type="revolute">
    <parent link="rh_upperleg"/>
    <child link="rh_lowerleg"/>
    <origin xyz="0.35 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.3490659" upper="2.443461" effort="150" velocity="12"/>
    <dynamics damping="0.1"/>
  </joint>
  <link name="rh_lowerleg">
    <inertial>
      <origin xyz="0.1254 -4e-05 0.0001" rpy="0 0 0"/>
      <mass value="0.881"/>
      <inertia ixx="0.00047" ixy="-6e-05" ixz="1e-05" iyy="0.01256" iyz="0" izz="0.01233"/>
    </inertial>
    <collision>
      <origin xyz="0.162125 0 0" rpy="0 1.570796327 0"/>
      <geometry><cylinder radius="0.02" length="0.32425"/></geometry>
    </collision>
  </link>
  <joint name="rh_foot_joint" type="fixed">
    <parent link="rh_lowerleg"/>
    <child link="rh_foot"/>
    <origin xyz="0.346 0 0" rpy="1.570796327 0 -1.570796327"/>
  </joint>
  <link name="rh_foot">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1e-06"/>
      <inertia ixx="1e-06" ixy="0" ixz="0" iyy="1e-06" iyz="0" izz="1e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.02175"/></geometry>
    </collision>
  </link>
</robot>
