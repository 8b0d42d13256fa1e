obstacles:
  - {name: rock, mesh: ../meshes/cube.obj, scale: [1e300, 1e300, 1e300]}
