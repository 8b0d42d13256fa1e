<?xml version="1.0"?>
<robot name="missing_relative_mesh">
  <link name="base">
    <collision>
      <geometry><mesh filename="meshes/missing.stl"/></geometry>
    </collision>
  </link>
</robot>
