# Solo12 as published in example-robot-data (solo_description, BSD-3-Clause), used unmodified;
# meshes on the package search path (docs/robot-description.md).
name: solo12
urdf: package://example-robot-data/robots/solo_description/robots/solo12.urdf
srdf: package://example-robot-data/robots/solo_description/srdf/solo.srdf
# The URDF's limits are +-10 rad (no real limit, EXAMPLE-ROBOT-DATA.md): narrowed to a range
# that keeps each leg on its side of the body and the knees bending one way.
joint_limits:
  FL_HAA: [-0.9, 0.9]
  FR_HAA: [-0.9, 0.9]
  HL_HAA: [-0.9, 0.9]
  HR_HAA: [-0.9, 0.9]
  FL_HFE: [-1.6, 2.6]
  FR_HFE: [-1.6, 2.6]
  HL_HFE: [-2.6, 1.6]
  HR_HFE: [-2.6, 1.6]
  FL_KFE: [-2.8, 0.0]
  FR_KFE: [-2.8, 0.0]
  HL_KFE: [0.0, 2.8]
  HR_KFE: [0.0, 2.8]
limbs:
  # Point contacts on the underside of the foot's rounded tip (radius 0.016 about the foot
  # frame): 0.016 along the world's down direction at the standing posture, expressed in the
  # foot frame (`acyclic info` prints "world down in the effector frame"). The small robot gets
  # a small contact zone.
  - {name: fl, root_joint: FL_HAA, effector_frame: FL_FOOT, effector_offset: [-0.01142, -0.0016, -0.01109], contact_zone: {radius: 0.03}}
  - {name: fr, root_joint: FR_HAA, effector_frame: FR_FOOT, effector_offset: [-0.01142, 0.0016, -0.01109], contact_zone: {radius: 0.03}}
  - {name: hl, root_joint: HL_HAA, effector_frame: HL_FOOT, effector_offset: [0.01142, -0.0016, -0.01109], contact_zone: {radius: 0.03}}
  - {name: hr, root_joint: HR_HAA, effector_frame: HR_FOOT, effector_offset: [0.01142, 0.0016, -0.01109], contact_zone: {radius: 0.03}}
trunk_volume:
  links: [base_link]
reference_postures:
  standing: {srdf: standing}
default_posture: standing
