# HyQ as published in example-robot-data (hyq_description, BSD-3-Clause), used unmodified.
# The URDF, SRDF and meshes are found on the package search path (docs/robot-description.md):
#   ROS_PACKAGE_PATH=/path/to/folder/holding/example-robot-data acyclic info hyq.yaml
name: hyq_erd
urdf: package://example-robot-data/robots/hyq_description/robots/hyq_no_sensors.urdf
srdf: package://example-robot-data/robots/hyq_description/srdf/hyq.srdf
limbs:
  # Point contacts on the underside of the foot sphere (radius 0.02175): 0.021 along the foot
  # frame's -z, the shank axis (as data/robots/hyq/hyq.yaml). The lower-leg cylinder reaches the
  # foot; the contact zone (docs/contact-generation.md) lets it touch the ground near the foot.
  - {name: lf, root_joint: lf_haa_joint, effector_frame: lf_foot, effector_offset: [0, 0, -0.021]}
  - {name: rf, root_joint: rf_haa_joint, effector_frame: rf_foot, effector_offset: [0, 0, -0.021]}
  - {name: lh, root_joint: lh_haa_joint, effector_frame: lh_foot, effector_offset: [0, 0, -0.021]}
  - {name: rh, root_joint: rh_haa_joint, effector_frame: rh_foot, effector_offset: [0, 0, -0.021]}
# W0: the trunk and the upper legs at the standing posture (their meshes hang below the trunk
# box: with the trunk alone the guide passes low over the blocks and the upper legs hit their
# faces; 40 % of 100 seeds solved on darpareduced against 85 % of 20 with this W0).
trunk_volume:
  links: [trunk, lf_upperleg, rf_upperleg, lh_upperleg, rh_upperleg]
reference_postures:
  standing: {srdf: standing}   # the SRDF's group_state (root at z = 0.5775: foot centres on z = 0)
default_posture: standing
