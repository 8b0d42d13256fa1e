<?xml version="1.0"?>
<!-- A one-leg test robot for the contact-acceptance rule (tests/contact/test_contact_acceptance.cpp):
     a base box, a hip joint, a shank cylinder that reaches the foot, a foot box welded to the
     shank (fixed joint) and a sole frame below the foot without geometry of its own, as Talos'
     leg_*_6_link / *_sole_link. With the root at z = 0.65 and the hip at 0 the sole is on z = 0. -->
<robot name="zone_leg">
  <link name="base">
    <inertial><mass value="5"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="0.2 0.2 0.1"/></geometry></collision>
  </link>
  <joint name="hip" type="revolute">
    <parent link="base"/><child link="shank"/><origin xyz="0 0 -0.1"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
  <link name="shank">
    <inertial><origin xyz="0 0 -0.25"/><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 -0.25"/><geometry><cylinder radius="0.02" length="0.5"/></geometry></collision>
  </link>
  <joint name="ankle" type="fixed">
    <parent link="shank"/><child link="foot"/><origin xyz="0 0 -0.5"/>
  </joint>
  <link name="foot">
    <inertial><mass value="0.5"/><inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 -0.025"/><geometry><box size="0.2 0.1 0.05"/></geometry></collision>
  </link>
  <joint name="sole_joint" type="fixed">
    <parent link="foot"/><child link="sole"/><origin xyz="0 0 -0.05"/>
  </joint>
  <link name="sole"/>
</robot>
