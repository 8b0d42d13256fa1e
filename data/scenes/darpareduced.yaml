# The DRC-style rubble field of hpp-environments (meshes/multicontact/darpareduced.stl, BSD-2;
# the scene of hpp-rbprm's own HyQ demo): 376 triangles, x -3.22..3.65, y -0.76..0.67,
# z 0..0.34, one obstacle. Not shipped here: found on the package search path
# (docs/robot-description.md), e.g. ROS_PACKAGE_PATH=/path/to/folder/holding/hpp-environments.
obstacles:
  - name: darpareduced
    mesh: package://hpp-environments/meshes/multicontact/darpareduced.stl
