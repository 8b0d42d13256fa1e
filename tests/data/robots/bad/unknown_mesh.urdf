<?xml version="1.0"?>
<robot name="unknown_mesh">
  <link name="base">
    <collision>
      <geometry><mesh filename="package://nowhere_pkg/meshes/missing.stl"/></geometry>
    </collision>
  </link>
</robot>
