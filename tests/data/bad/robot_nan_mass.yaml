urdf: nan_mass.urdf
limbs:
  - name: l
    root_joint: j1
    effector_frame: b
reference_postures:
  ref: {}
