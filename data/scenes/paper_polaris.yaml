# The utility vehicle of hpp-rbprm's HRP-2 car egress demo (paper scenario 2): polaris.stl of
# hpp-environments (meshes/multicontact/), one mesh of 7762 triangles. It is NOT in this
# repository: the mesh is found on the package search path (README "Real robots and scenes",
# docs/robot-description.md), e.g. ROS_PACKAGE_PATH=/path/to/folder/holding/hpp-environments.
# Without it the file does not load ("package 'hpp-environments' not found") and the tests that
# use it skip. Measured layout: ground z = 0; cabin floor z ~ 0.5;
# seat z ~ 0.9-1.0; door on the -y side over a platform at z = 0.37 (x 0..0.65,
# y -1.45..-0.64), then steps at z = 0.22 (x 0.70..0.94) and 0.12 (x 1.04..1.28) down to the ground.
obstacles:
  - name: polaris
    mesh: package://hpp-environments/meshes/multicontact/polaris.stl
