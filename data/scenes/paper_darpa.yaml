# The DRC-style rubble of hpp-rbprm's HyQ demo: darpa.stl of hpp-environments
# (meshes/multicontact/), 626 triangles: a ground plane x -4.29..4.53, y -0.76..0.67 and
# cinder blocks (tops flat or tilted by 15 deg, up to 0.30 m high) for x in about -1..1.5. Not in
# this repository: found on the package search path (see paper_polaris.yaml); without it the
# file does not load and the tests skip.
obstacles:
  - name: darpa
    mesh: package://hpp-environments/meshes/multicontact/darpa.stl
