# Talos as published in example-robot-data (talos_data, BSD-3-Clause), used unmodified:
# talos_reduced.urdf, with the soles on the URDF's own sole frames; meshes on the package
# search path (docs/robot-description.md).
name: talos
urdf: package://example-robot-data/robots/talos_data/robots/talos_reduced.urdf
srdf: package://example-robot-data/robots/talos_data/srdf/talos.srdf
limbs:
  # The sole frames are fixed children of leg_*_6_link (0.107 below the ankle): the foot mesh
  # on leg_*_6_link is the effector body. Sole rectangle: the foot's 0.2 x 0.11 print.
  - {name: rleg, root_joint: leg_right_1_joint, effector_frame: right_sole_link, contact_type: surface, sole_size: [0.2, 0.11]}
  - {name: lleg, root_joint: leg_left_1_joint, effector_frame: left_sole_link, contact_type: surface, sole_size: [0.2, 0.11]}
  # The right hand: a point contact at the gripper base.
  - {name: rarm, root_joint: arm_right_1_joint, effector_frame: gripper_right_base_link, heuristic: efort}
trunk_volume:
  links: [torso_2_link, base_link]
reference_postures:
  half_sitting: {srdf: half_sitting}   # root at z = 1.01927 puts the soles on z = 0
default_posture: half_sitting
