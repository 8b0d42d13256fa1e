# HyQ robot description (format: docs/robot-description.md). Figures: the sources cited in hyq.urdf.
name: hyq
urdf: hyq.urdf
floating_base: true
limbs:
  # Point contacts 0.021 below the foot-sphere centre along the foot's -z (the contact offset
  # of hpp-rbprm's HyQ, FACTS 1.7; the sphere radius is 0.02175, FACTS 1.5). The foot's -z is
  # the shank axis, so the point sits on the sphere's underside for a near-vertical shank.
  # For a point contact only the position is constrained; the normal is not used.
  - name: lf
    root_joint: lf_haa_joint
    effector_frame: lf_foot
    effector_offset: [0, 0, -0.021]
    contact_normal: [0, 0, 1]
    contact_type: point
    heuristic: manipulability
  - name: rf
    root_joint: rf_haa_joint
    effector_frame: rf_foot
    effector_offset: [0, 0, -0.021]
    contact_normal: [0, 0, 1]
    contact_type: point
    heuristic: manipulability
  - name: lh
    root_joint: lh_haa_joint
    effector_frame: lh_foot
    effector_offset: [0, 0, -0.021]
    contact_normal: [0, 0, 1]
    contact_type: point
    heuristic: manipulability
  - name: rh
    root_joint: rh_haa_joint
    effector_frame: rh_foot
    effector_offset: [0, 0, -0.021]
    contact_normal: [0, 0, 1]
    contact_type: point
    heuristic: manipulability
# W0 of the paper: the trunk.
trunk_volume:
  links: [trunk]
reference_postures:
  # SRDF "standing" of example-robot-data (FACTS 1.6), whose root height 0.5775 puts the foot
  # centres at z = 0; raised by 0.01507 so that the contact points above are on z = 0.
  standing:
    root: {xyz: [0, 0, 0.59257], quaternion: [0, 0, 0, 1]}
    joints:
      lf_haa_joint: -0.2
      rf_haa_joint: -0.2
      lh_haa_joint: -0.2
      rh_haa_joint: -0.2
      lf_hfe_joint: 0.75
      rf_hfe_joint: 0.75
      lh_hfe_joint: -0.75
      rh_hfe_joint: -0.75
      lf_kfe_joint: -1.5
      rf_kfe_joint: -1.5
      lh_kfe_joint: 1.5
      rh_kfe_joint: 1.5
default_posture: standing
