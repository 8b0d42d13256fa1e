# The DRC-style rubble of hpp-rbprm's HyQ demo: darpa.stl of hpp-environments
# (/work/shared/scenes/README.md), 626 triangles: a ground plane x -4.29..4.53, y -0.76..0.67 and
# cinder blocks (tops flat or tilted by 15 deg, up to 0.30 m high) for x in about -1..1.5. Not in
# this repository: the path is relative to this file and reaches the shared scene folder beside
# the clone (see paper_polaris.yaml); without it the file does not load and the tests skip.
obstacles:
  - name: darpa
    mesh: ../../../shared/scenes/hpp-environments/meshes/multicontact/darpa.stl
