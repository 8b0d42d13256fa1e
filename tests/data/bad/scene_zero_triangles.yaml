obstacles:
  - {name: flat, mesh: zero_triangles.obj}
