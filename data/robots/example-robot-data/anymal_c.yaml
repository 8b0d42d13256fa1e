# ANYmal C as published in example-robot-data (anymal_c_simple_description, BSD-3-Clause),
# used unmodified; meshes on the package search path (docs/robot-description.md).
name: anymal_c
urdf: package://example-robot-data/robots/anymal_c_simple_description/urdf/anymal.urdf
srdf: package://example-robot-data/robots/anymal_c_simple_description/srdf/anymal.srdf
limbs:
  # Point contacts at the foot frames (the foot sphere's centre); the shank geometry reaches
  # close to the foot, inside the contact zone.
  - {name: lf, root_joint: LF_HAA, effector_frame: LF_FOOT}
  - {name: rf, root_joint: RF_HAA, effector_frame: RF_FOOT}
  - {name: lh, root_joint: LH_HAA, effector_frame: LH_FOOT}
  - {name: rh, root_joint: RH_HAA, effector_frame: RH_FOOT}
trunk_volume:
  links: [base]
reference_postures:
  standing: {srdf: standing}
default_posture: standing
