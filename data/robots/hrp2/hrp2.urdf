<?xml version="1.0"?>
<!--
  HRP-2 (Kawada/AIST, LAAS "HRP-2 No.14"), 30 actuated joints, written by hand for acyclic.
  No original HRP-2 model file is public; every figure comes from the public sources named below
  ("FACTS n.m": the section of the facts sheet, kept with the project's test data, that collects them):
  - kinematic tree, joint origins and axes: FACTS 2.3 (reconstructed from the gepetto-viewer motion
    file in humanoid-path-planner/hpp-rbprm-corba script/siggraph_asia/stairs/stairs, legs validated
    on andreadelprete/pinocchio_inv_dyn data/hrp2_configs_coplanar). All joint origins have zero
    rotation: every link frame is parallel to the waist at q = 0.
  - joint limits, velocity and torque limits: FACTS 2.4 (stack-of-tasks/sot-torque-control
    robot_data_test.py and andreadelprete/pinocchio_inv_dyn sot_utils.py).
  - link masses: FACTS 2.7 (orthez/orthoklampt deprecated/iksolver_hrp2.h, hrp2_14 link masses); the
    five HAND_LINK masses of each hand are lumped into *ARM_LINK6 (the gripper of this reduced model).
    Total 56.87 kg.
  - HEAD_LINK0/1 COM and inertia: FACTS 2.7 (hpp-rbprm-corba ROM data, hrp2_trunk_flexible).
  - OTHER LINK COMs AND INERTIAS ARE NOT PUBLIC: each is a solid box of the link's mass, sized from the
    link dimensions (I = m/12 (b^2 + c^2) ...), centred where the link's geometry is; the waist and
    torso COMs sit in the upper part of their boxes so that the whole-body COM at half-sitting is
    close to the published 0.808 m (FACTS 2.8, jrl-walkgen).
  - collision geometry: primitives sized from the facts (FACTS 2.3, 2.5, 2.10): sole boxes 0.23 x 0.131
    under the ankle (bottom at -0.105, centre x +0.015, y 0.0095 outward), cylinders for thighs, shanks
    and arm segments, boxes for waist, torso (hrp2_trunk_torso.stl extent), head and hands.
  - fixed sensor frames: soles (ankle - 0.105, FACTS 2.5), chest IMU (-0.13, 0, 0.118) in the chest
    frame (FACTS 2.9, stack-of-tasks/sot-hrp2 hrp2.py).
-->
<robot name="hrp2">
  <!-- waist (root link); FACTS 2.7 mass -->
  <link name="BODY">
    <inertial>
      <origin xyz="-0.01 0 0.14" rpy="0 0 0"/>
      <mass value="15.0295"/>
      <inertia ixx="0.16282" ixy="0" ixz="0" iyy="0.128377" iyz="0" izz="0.191"/>
    </inertial>
    <collision>
      <origin xyz="-0.01 0 0.08" rpy="0 0 0"/>
      <geometry><box size="0.25 0.3 0.2"/></geometry>
    </collision>
  </link>
  <!-- hip yaw; origin FACTS 2.3 -->
  <joint name="RLEG_JOINT0" type="revolute">
    <parent link="BODY"/>
    <child link="RLEG_LINK0"/>
    <origin xyz="0 -0.06 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.785398" upper="0.523599" velocity="3.5411" effort="86"/>
  </joint>
  <link name="RLEG_LINK0">
    <inertial>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <mass value="1.23548"/>
      <inertia ixx="0.00205913" ixy="0" ixz="0" iyy="0.00205913" iyz="0" izz="0.00205913"/>
    </inertial>
  </link>
  <!-- hip roll -->
  <joint name="RLEG_JOINT1" type="revolute">
    <parent link="RLEG_LINK0"/>
    <child link="RLEG_LINK1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.610865" upper="0.349066" velocity="3.8095" effort="175"/>
  </joint>
  <link name="RLEG_LINK1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.80553"/>
      <inertia ixx="0.00134255" ixy="0" ixz="0" iyy="0.00134255" iyz="0" izz="0.00134255"/>
    </inertial>
  </link>
  <!-- hip pitch -->
  <joint name="RLEG_JOINT2" type="revolute">
    <parent link="RLEG_LINK1"/>
    <child link="RLEG_LINK2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.18166" upper="0.733038" velocity="4.4223" effort="151"/>
  </joint>
  <!-- thigh, 0.300 long -->
  <link name="RLEG_LINK2">
    <inertial>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <mass value="2.07632"/>
      <inertia ixx="0.0173027" ixy="0" ixz="0" iyy="0.0173027" iyz="0" izz="0.00346053"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.22"/></geometry>
    </collision>
  </link>
  <!-- knee -->
  <joint name="RLEG_JOINT3" type="revolute">
    <parent link="RLEG_LINK2"/>
    <child link="RLEG_LINK3"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.0349066" upper="2.61799" velocity="3.9801" effort="168"/>
  </joint>
  <!-- shank, 0.300 long -->
  <link name="RLEG_LINK3">
    <inertial>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <mass value="1.74762"/>
      <inertia ixx="0.0142868" ixy="0" ixz="0" iyy="0.0142868" iyz="0" izz="0.00235929"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.22"/></geometry>
    </collision>
  </link>
  <!-- ankle pitch; the 0.035 lateral offset sits here as in FACTS 2.3 -->
  <joint name="RLEG_JOINT4" type="revolute">
    <parent link="RLEG_LINK3"/>
    <child link="RLEG_LINK4"/>
    <origin xyz="0 -0.035 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.309" upper="0.733038" velocity="5.0794" effort="131"/>
  </joint>
  <link name="RLEG_LINK4">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.65375"/>
      <inertia ixx="0.000697333" ixy="0" ixz="0" iyy="0.000697333" iyz="0" izz="0.000697333"/>
    </inertial>
  </link>
  <!-- ankle roll -->
  <joint name="RLEG_JOINT5" type="revolute">
    <parent link="RLEG_LINK4"/>
    <child link="RLEG_LINK5"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.349066" upper="0.610865" velocity="9.1429" effort="73"/>
  </joint>
  <!-- foot (r_ankle / l_ankle); sole 0.23 x 0.131, bottom 0.105 below the ankle (FACTS 2.5) -->
  <link name="RLEG_LINK5">
    <inertial>
      <origin xyz="0.015 -0.0095 -0.06" rpy="0 0 0"/>
      <mass value="1.63877"/>
      <inertia ixx="0.00344975" ixy="0" ixz="0" iyy="0.00833041" iyz="0" izz="0.00956782"/>
    </inertial>
    <collision>
      <origin xyz="0.015 -0.0095 -0.08" rpy="0 0 0"/>
      <geometry><box size="0.23 0.131 0.05"/></geometry>
    </collision>
  </link>
  <!-- sole frame (FACTS 2.5) -->
  <joint name="RLEG_SOLE_JOINT" type="fixed">
    <parent link="RLEG_LINK5"/>
    <child link="r_sole"/>
    <origin xyz="0 0 -0.105" rpy="0 0 0"/>
  </joint>
  <link name="r_sole">
  </link>
  <!-- hip yaw; origin FACTS 2.3 -->
  <joint name="LLEG_JOINT0" type="revolute">
    <parent link="BODY"/>
    <child link="LLEG_LINK0"/>
    <origin xyz="0 0.06 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.523599" upper="0.785398" velocity="3.5411" effort="86"/>
  </joint>
  <link name="LLEG_LINK0">
    <inertial>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <mass value="1.23548"/>
      <inertia ixx="0.00205913" ixy="0" ixz="0" iyy="0.00205913" iyz="0" izz="0.00205913"/>
    </inertial>
  </link>
  <!-- hip roll -->
  <joint name="LLEG_JOINT1" type="revolute">
    <parent link="LLEG_LINK0"/>
    <child link="LLEG_LINK1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.349066" upper="0.610865" velocity="3.8095" effort="175"/>
  </joint>
  <link name="LLEG_LINK1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.80553"/>
      <inertia ixx="0.00134255" ixy="0" ixz="0" iyy="0.00134255" iyz="0" izz="0.00134255"/>
    </inertial>
  </link>
  <!-- hip pitch -->
  <joint name="LLEG_JOINT2" type="revolute">
    <parent link="LLEG_LINK1"/>
    <child link="LLEG_LINK2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.18166" upper="0.733038" velocity="4.4223" effort="151"/>
  </joint>
  <!-- thigh, 0.300 long -->
  <link name="LLEG_LINK2">
    <inertial>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <mass value="2.07632"/>
      <inertia ixx="0.0173027" ixy="0" ixz="0" iyy="0.0173027" iyz="0" izz="0.00346053"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.22"/></geometry>
    </collision>
  </link>
  <!-- knee -->
  <joint name="LLEG_JOINT3" type="revolute">
    <parent link="LLEG_LINK2"/>
    <child link="LLEG_LINK3"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.0349066" upper="2.61799" velocity="3.9801" effort="168"/>
  </joint>
  <!-- shank, 0.300 long -->
  <link name="LLEG_LINK3">
    <inertial>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <mass value="1.74762"/>
      <inertia ixx="0.0142868" ixy="0" ixz="0" iyy="0.0142868" iyz="0" izz="0.00235929"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.22"/></geometry>
    </collision>
  </link>
  <!-- ankle pitch; the 0.035 lateral offset sits here as in FACTS 2.3 -->
  <joint name="LLEG_JOINT4" type="revolute">
    <parent link="LLEG_LINK3"/>
    <child link="LLEG_LINK4"/>
    <origin xyz="0 0.035 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.309" upper="0.733038" velocity="5.0794" effort="131"/>
  </joint>
  <link name="LLEG_LINK4">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.65375"/>
      <inertia ixx="0.000697333" ixy="0" ixz="0" iyy="0.000697333" iyz="0" izz="0.000697333"/>
    </inertial>
  </link>
  <!-- ankle roll -->
  <joint name="LLEG_JOINT5" type="revolute">
    <parent link="LLEG_LINK4"/>
    <child link="LLEG_LINK5"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.610865" upper="0.349066" velocity="9.1429" effort="73"/>
  </joint>
  <!-- foot (r_ankle / l_ankle); sole 0.23 x 0.131, bottom 0.105 below the ankle (FACTS 2.5) -->
  <link name="LLEG_LINK5">
    <inertial>
      <origin xyz="0.015 0.0095 -0.06" rpy="0 0 0"/>
      <mass value="1.63877"/>
      <inertia ixx="0.00344975" ixy="0" ixz="0" iyy="0.00833041" iyz="0" izz="0.00956782"/>
    </inertial>
    <collision>
      <origin xyz="0.015 0.0095 -0.08" rpy="0 0 0"/>
      <geometry><box size="0.23 0.131 0.05"/></geometry>
    </collision>
  </link>
  <!-- sole frame (FACTS 2.5) -->
  <joint name="LLEG_SOLE_JOINT" type="fixed">
    <parent link="LLEG_LINK5"/>
    <child link="l_sole"/>
    <origin xyz="0 0 -0.105" rpy="0 0 0"/>
  </joint>
  <link name="l_sole">
  </link>
  <!-- torso yaw -->
  <joint name="CHEST_JOINT0" type="revolute">
    <parent link="BODY"/>
    <child link="CHEST_LINK0"/>
    <origin xyz="0.032 0 0.3507" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.785398" upper="0.785398" velocity="4.4022" effort="151"/>
  </joint>
  <link name="CHEST_LINK0">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.786369"/>
      <inertia ixx="0.00131062" ixy="0" ixz="0" iyy="0.00131062" iyz="0" izz="0.00131062"/>
    </inertial>
  </link>
  <!-- torso pitch -->
  <joint name="CHEST_JOINT1" type="revolute">
    <parent link="CHEST_LINK0"/>
    <child link="CHEST_LINK1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.0872665" upper="1.0472" velocity="2.3963" effort="278"/>
  </joint>
  <!-- torso -->
  <link name="CHEST_LINK1">
    <inertial>
      <origin xyz="-0.04 0 0.2" rpy="0 0 0"/>
      <mass value="11.5246"/>
      <inertia ixx="0.235486" ixy="0" ixz="0" iyy="0.2109" iyz="0" izz="0.197455"/>
    </inertial>
    <collision>
      <origin xyz="-0.04 0 0.12" rpy="0 0 0"/>
      <geometry><box size="0.3 0.34 0.36"/></geometry>
    </collision>
  </link>
  <!-- accelerometer/gyrometer frame (FACTS 2.9) -->
  <joint name="IMU_JOINT" type="fixed">
    <parent link="CHEST_LINK1"/>
    <child link="imu"/>
    <origin xyz="-0.13 0 0.118" rpy="0 0 0"/>
  </joint>
  <link name="imu">
  </link>
  <!-- head yaw -->
  <joint name="HEAD_JOINT0" type="revolute">
    <parent link="CHEST_LINK1"/>
    <child link="HEAD_LINK0"/>
    <origin xyz="-0.007 0 0.2973" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.785398" upper="0.785398" velocity="6.8768" effort="9.6"/>
  </joint>
  <!-- FACTS 2.7 inertia -->
  <link name="HEAD_LINK0">
    <inertial>
      <origin xyz="-0.00087533 0.00426199 -0.00802747" rpy="0 0 0"/>
      <mass value="0.374766"/>
      <inertia ixx="0.00039945" ixy="-9.9e-07" ixz="2.26e-06" iyy="0.00022558" iyz="-1.181e-05" izz="0.00036246"/>
    </inertial>
  </link>
  <!-- head pitch -->
  <joint name="HEAD_JOINT1" type="revolute">
    <parent link="HEAD_LINK0"/>
    <child link="HEAD_LINK1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.523599" upper="0.785398" velocity="6.8768" effort="9.6"/>
  </joint>
  <!-- head; ~0.19 above the head joints (1.539 m overall height, FACTS 2.3) -->
  <link name="HEAD_LINK1">
    <inertial>
      <origin xyz="0.01298846 8.605e-05 0.07876058" rpy="0 0 0"/>
      <mass value="0.993355"/>
      <inertia ixx="0.00539717" ixy="-2.165e-05" ixz="0.0006933" iyy="0.00457493" iyz="-6.372e-05" izz="0.00590682"/>
    </inertial>
    <collision>
      <origin xyz="0.01 0 0.105" rpy="0 0 0"/>
      <geometry><box size="0.2 0.16 0.17"/></geometry>
    </collision>
  </link>
  <!-- shoulder pitch -->
  <joint name="RARM_JOINT0" type="revolute">
    <parent link="CHEST_LINK1"/>
    <child link="RARM_LINK0"/>
    <origin xyz="0.008 -0.25 0.181" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.14159" upper="1.0472" velocity="4.1704" effort="160"/>
  </joint>
  <link name="RARM_LINK0">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.810076"/>
      <inertia ixx="0.00135013" ixy="0" ixz="0" iyy="0.00135013" iyz="0" izz="0.00135013"/>
    </inertial>
  </link>
  <!-- shoulder roll -->
  <joint name="RARM_JOINT1" type="revolute">
    <parent link="RARM_LINK0"/>
    <child link="RARM_LINK1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.65806" upper="0.174533" velocity="2.4192" effort="100"/>
  </joint>
  <link name="RARM_LINK1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.03448"/>
      <inertia ixx="0.00172413" ixy="0" ixz="0" iyy="0.00172413" iyz="0" izz="0.00172413"/>
    </inertial>
  </link>
  <!-- shoulder yaw -->
  <joint name="RARM_JOINT2" type="revolute">
    <parent link="RARM_LINK1"/>
    <child link="RARM_LINK2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.6057" upper="1.6057" velocity="4.157" effort="48"/>
  </joint>
  <!-- upper arm, 0.250 long -->
  <link name="RARM_LINK2">
    <inertial>
      <origin xyz="0 0 -0.125" rpy="0 0 0"/>
      <mass value="1.59929"/>
      <inertia ixx="0.00966238" ixy="0" ixz="0" iyy="0.00966238" iyz="0" izz="0.00266548"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.18"/></geometry>
    </collision>
  </link>
  <!-- elbow -->
  <joint name="RARM_JOINT3" type="revolute">
    <parent link="RARM_LINK2"/>
    <child link="RARM_LINK3"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.3911" upper="0.0349066" velocity="2.2378" effort="108"/>
  </joint>
  <!-- forearm, 0.250 long -->
  <link name="RARM_LINK3">
    <inertial>
      <origin xyz="0 0 -0.125" rpy="0 0 0"/>
      <mass value="0.77725"/>
      <inertia ixx="0.00457282" ixy="0" ixz="0" iyy="0.00457282" iyz="0" izz="0.00104929"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.16"/></geometry>
    </collision>
  </link>
  <!-- wrist yaw -->
  <joint name="RARM_JOINT4" type="revolute">
    <parent link="RARM_LINK3"/>
    <child link="RARM_LINK4"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.6057" upper="1.6057" velocity="4.7279" effort="13.9"/>
  </joint>
  <link name="RARM_LINK4">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.554669"/>
      <inertia ixx="0.000591647" ixy="0" ixz="0" iyy="0.000591647" iyz="0" izz="0.000591647"/>
    </inertial>
  </link>
  <!-- wrist pitch -->
  <joint name="RARM_JOINT5" type="revolute">
    <parent link="RARM_LINK4"/>
    <child link="RARM_LINK5"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.6057" upper="1.6057" velocity="3.1673" effort="63"/>
  </joint>
  <!-- wrist (r_wrist / l_wrist) with the palm; rbprm hand contact at (0, 0, -0.1075) (FACTS 2.10) -->
  <link name="RARM_LINK5">
    <inertial>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <mass value="0.573818"/>
      <inertia ixx="0.000784218" ixy="0" ixz="0" iyy="0.000784218" iyz="0" izz="0.000612073"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <geometry><box size="0.08 0.08 0.1"/></geometry>
    </collision>
  </link>
  <!-- gripper; right +x, left -x (FACTS 2.3) -->
  <joint name="RARM_JOINT6" type="revolute">
    <parent link="RARM_LINK5"/>
    <child link="RARM_LINK6"/>
    <origin xyz="0 0.02 -0.095" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.7854" velocity="5.6813" effort="3"/>
  </joint>
  <!-- gripper + lumped HAND_LINK0-4 masses; geometry unknown (FACTS 2.11): no collision -->
  <link name="RARM_LINK6">
    <inertial>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <mass value="0.572648"/>
      <inertia ixx="0.000596508" ixy="0" ixz="0" iyy="0.000596508" iyz="0" izz="0.000238603"/>
    </inertial>
  </link>
  <!-- shoulder pitch -->
  <joint name="LARM_JOINT0" type="revolute">
    <parent link="CHEST_LINK1"/>
    <child link="LARM_LINK0"/>
    <origin xyz="0.008 0.25 0.181" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.14159" upper="1.0472" velocity="4.1704" effort="160"/>
  </joint>
  <link name="LARM_LINK0">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.810076"/>
      <inertia ixx="0.00135013" ixy="0" ixz="0" iyy="0.00135013" iyz="0" izz="0.00135013"/>
    </inertial>
  </link>
  <!-- shoulder roll -->
  <joint name="LARM_JOINT1" type="revolute">
    <parent link="LARM_LINK0"/>
    <child link="LARM_LINK1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.174533" upper="1.65806" velocity="2.4192" effort="100"/>
  </joint>
  <link name="LARM_LINK1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.03448"/>
      <inertia ixx="0.00172413" ixy="0" ixz="0" iyy="0.00172413" iyz="0" izz="0.00172413"/>
    </inertial>
  </link>
  <!-- shoulder yaw -->
  <joint name="LARM_JOINT2" type="revolute">
    <parent link="LARM_LINK1"/>
    <child link="LARM_LINK2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.6057" upper="1.6057" velocity="4.157" effort="48"/>
  </joint>
  <!-- upper arm, 0.250 long -->
  <link name="LARM_LINK2">
    <inertial>
      <origin xyz="0 0 -0.125" rpy="0 0 0"/>
      <mass value="1.59929"/>
      <inertia ixx="0.00966238" ixy="0" ixz="0" iyy="0.00966238" iyz="0" izz="0.00266548"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.18"/></geometry>
    </collision>
  </link>
  <!-- elbow -->
  <joint name="LARM_JOINT3" type="revolute">
    <parent link="LARM_LINK2"/>
    <child link="LARM_LINK3"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.3911" upper="0.0349066" velocity="2.2378" effort="108"/>
  </joint>
  <!-- forearm, 0.250 long -->
  <link name="LARM_LINK3">
    <inertial>
      <origin xyz="0 0 -0.125" rpy="0 0 0"/>
      <mass value="0.77725"/>
      <inertia ixx="0.00457282" ixy="0" ixz="0" iyy="0.00457282" iyz="0" izz="0.00104929"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.16"/></geometry>
    </collision>
  </link>
  <!-- wrist yaw -->
  <joint name="LARM_JOINT4" type="revolute">
    <parent link="LARM_LINK3"/>
    <child link="LARM_LINK4"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.6057" upper="1.6057" velocity="4.7279" effort="13.9"/>
  </joint>
  <link name="LARM_LINK4">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.554669"/>
      <inertia ixx="0.000591647" ixy="0" ixz="0" iyy="0.000591647" iyz="0" izz="0.000591647"/>
    </inertial>
  </link>
  <!-- wrist pitch -->
  <joint name="LARM_JOINT5" type="revolute">
    <parent link="LARM_LINK4"/>
    <child link="LARM_LINK5"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.6057" upper="1.6057" velocity="3.1673" effort="63"/>
  </joint>
  <!-- wrist (r_wrist / l_wrist) with the palm; rbprm hand contact at (0, 0, -0.1075) (FACTS 2.10) -->
  <link name="LARM_LINK5">
    <inertial>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <mass value="0.573818"/>
      <inertia ixx="0.000784218" ixy="0" ixz="0" iyy="0.000784218" iyz="0" izz="0.000612073"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <geometry><box size="0.08 0.08 0.1"/></geometry>
    </collision>
  </link>
  <!-- gripper; right +x, left -x (FACTS 2.3) -->
  <joint name="LARM_JOINT6" type="revolute">
    <parent link="LARM_LINK5"/>
    <child link="LARM_LINK6"/>
    <origin xyz="0 -0.02 -0.095" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="0.7854" velocity="5.6813" effort="3"/>
  </joint>
  <!-- gripper + lumped HAND_LINK0-4 masses; geometry unknown (FACTS 2.11): no collision -->
  <link name="LARM_LINK6">
    <inertial>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <mass value="0.572648"/>
      <inertia ixx="0.000596508" ixy="0" ixz="0" iyy="0.000596508" iyz="0" izz="0.000238603"/>
    </inertial>
  </link>
</robot>
