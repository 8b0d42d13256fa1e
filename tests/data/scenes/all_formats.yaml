# One obstacle per mesh format core loadMesh reads, plus both primitives (test fixture).
obstacles:
  - name: stl_ascii
    mesh: ../meshes/cube_ascii.stl
    pose: {xyz: [0, 0, 0]}
  - name: stl_binary
    mesh: ../meshes/cube_binary.stl
    pose: {xyz: [2, 0, 0]}
  - name: obj
    mesh: ../meshes/cube.obj
    scale: [2, 1, 0.5]
    pose: {xyz: [4, 0, 0], rpy: [0, 0, 1.5707963267948966]}
  - name: ply
    mesh: ../meshes/cube.ply
    pose: {xyz: [6, 0, 0], quaternion: [0, 0, 0, 1]}
    friction: 0.3
  - name: dae
    mesh: ../meshes/cube_cm_offset.dae   # centimetres, node offset 1 m along z
    contact: false
  - name: floor
    box: {size: [10, 4, 0.1]}
    pose: {xyz: [3, 0, -0.55]}
  - name: pole
    cylinder: {radius: 0.05, length: 1.0}
    pose: {xyz: [8, 0, 0]}
