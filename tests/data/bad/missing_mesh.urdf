<robot name="meshless">
  <link name="a"><collision><geometry><mesh filename="package://ghost_pkg/meshes/ghost.stl"/></geometry></collision></link>
</robot>
