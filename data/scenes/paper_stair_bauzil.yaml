# The stairs of hpp-rbprm's HRP-2 stair demo: stair_bauzil.stl of hpp-environments
# (meshes/multicontact/), 74 triangles: a ground slab (top z = 0, x -1.79..0.17), four
# 5 cm thick treads 30 cm deep, tops at 0.15, 0.30, 0.45, 0.60 (x from 0.30 to 1.50, y -1.16..0.60),
# and a platform at 0.60 (x 1.52..5.90). Not in this repository: found on the package
# search path (see paper_polaris.yaml); without it the file does not load and the tests skip.
#
# The mesh has no handrail, only a zero-thickness 5 cm strip from (0.40, -1.195, 0.815) to
# (2.02, -1.195, 1.641) on the right of the stairs. A handrail for the right hand is added as
# an obstacle along that strip's centre line: radius 2 cm, length 1.8200 m, pitched by
# atan2(1.6217, 0.8263) about y (no posts: they would stand in the void under the treads).
obstacles:
  - name: stair_bauzil
    mesh: package://hpp-environments/meshes/multicontact/stair_bauzil.stl
  - name: handrail
    cylinder: {radius: 0.02, length: 1.8200}
    pose: {xyz: [1.21065, -1.195, 1.22778], rpy: [0, 1.0995588, 0]}
    friction: 0.8
