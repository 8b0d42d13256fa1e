# ANYmal C as published in example-robot-data (anymal_c_simple_description, BSD-3-Clause),
# used unmodified; meshes on the package search path (docs/robot-description.md).
name: anymal_c
urdf: package://example-robot-data/robots/anymal_c_simple_description/urdf/anymal.urdf
srdf: package://example-robot-data/robots/anymal_c_simple_description/srdf/anymal.srdf
# The URDF's HFE and KFE limits span +-9.42 rad (no real limit): narrowed to the range of the
# standing posture's side (front knees bend backwards, hind knees forwards).
joint_limits:
  LF_HFE: [-2.0, 2.0]
  RF_HFE: [-2.0, 2.0]
  LH_HFE: [-2.0, 2.0]
  RH_HFE: [-2.0, 2.0]
  LF_KFE: [-2.7, 0.0]
  RF_KFE: [-2.7, 0.0]
  LH_KFE: [0.0, 2.7]
  RH_KFE: [0.0, 2.7]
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
