<?xml version="1.0"?>
<robot name="garbage_mesh">
  <link name="base">
    <collision>
      <geometry><mesh filename="../../meshes/garbage.stl"/></geometry>
    </collision>
  </link>
</robot>
