obstacles:
  - {name: junk, mesh: broken_mesh.stl}
