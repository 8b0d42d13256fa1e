# The utility vehicle of hpp-rbprm's HRP-2 car egress demo (paper scenario 2): polaris.stl of
# hpp-environments (/work/shared/scenes/README.md), one mesh of 7762 triangles. It is NOT in this
# repository: the path below is relative to this file and reaches the shared scene folder that
# sits beside the clone (../shared/scenes from the repository root, where CMake's
# ACYCLIC_SHARED_DIR points by default). Without it the file does not load ("mesh file not
# found") and the tests that use it skip. Measured layout: ground z = 0; cabin floor z ~ 0.5;
# seat z ~ 0.9-1.0; door on the -y side over a platform at z = 0.37 (x 0..0.65,
# y -1.45..-0.64), then steps at z = 0.22 (x 0.70..0.94) and 0.12 (x 1.04..1.28) down to the ground.
obstacles:
  - name: polaris
    mesh: ../../../shared/scenes/hpp-environments/meshes/multicontact/polaris.stl
