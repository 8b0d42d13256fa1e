# HRP-2 robot description (format: docs/robot-description.md). Figures: the sources cited in hrp2.urdf.
name: hrp2
urdf: hrp2.urdf
srdf: hrp2.srdf
floating_base: true
# The two chest joints are planned with the root by P1 (r = 8 in the paper: 6 + 2).
extra_root_joints: [CHEST_JOINT0, CHEST_JOINT1]
limbs:
  # Legs and arms as in hpp-rbprm (FACTS 2.10): contact offsets and normals in the ankle / wrist
  # frames, rectangles 0.18 x 0.10 (feet) and 0.048 x 0.048 (hands), full sizes.
  - name: rleg
    root_joint: RLEG_JOINT0
    effector_frame: RLEG_LINK5
    effector_offset: [0, 0, -0.105]
    contact_normal: [0, 0, 1]
    contact_type: surface
    sole_size: [0.18, 0.10]
    heuristic: manipulability
  - name: lleg
    root_joint: LLEG_JOINT0
    effector_frame: LLEG_LINK5
    effector_offset: [0, 0, -0.105]
    contact_normal: [0, 0, 1]
    contact_type: surface
    sole_size: [0.18, 0.10]
    heuristic: manipulability
  # Hands: point contacts at the palm point of hpp-rbprm's HRP-2 (FACTS 2.6: (0, 0, -0.1075) in the
  # wrist frame). rbprm models them as 0.048 m square surfaces, which can never rest on a 2 cm
  # handrail (all four corners would need support); a point contact with friction can, and is
  # conservative for a grasp (it pushes only).
  - name: rarm
    root_joint: RARM_JOINT0
    effector_frame: RARM_LINK5
    effector_offset: [0, 0, -0.1075]
    contact_normal: [0, 0, 1]
    contact_type: point
    heuristic: efort
  - name: larm
    root_joint: LARM_JOINT0
    effector_frame: LARM_LINK5
    effector_offset: [0, 0, -0.1075]
    contact_normal: [0, 0, 1]
    contact_type: point
    heuristic: efort
# W0 of the paper: torso, head and upper legs (bounding boxes of their collision geometry in the
# default posture, in the root frame).
trunk_volume:
  links: [BODY, CHEST_LINK1, HEAD_LINK1, RLEG_LINK2, LLEG_LINK2]
reference_postures:
  # Half-sitting (FACTS 2.8; stack-of-tasks/sot-hrp2, pinocchio_inv_dyn): legs 0, 0, -26, 50, -24, 0 deg,
  # arms 15, -/+10, 0, -30, 0, 0 deg, grippers 0.174533; the soles are then flat at z = 0.
  half_sitting:
    root: {xyz: [0, 0, 0.648702], quaternion: [0, 0, 0, 1]}
    joints:
      RLEG_JOINT2: -0.453786
      RLEG_JOINT3: 0.872665
      RLEG_JOINT4: -0.418879
      LLEG_JOINT2: -0.453786
      LLEG_JOINT3: 0.872665
      LLEG_JOINT4: -0.418879
      RARM_JOINT0: 0.261799
      RARM_JOINT1: -0.174533
      RARM_JOINT3: -0.523599
      RARM_JOINT6: 0.174533
      LARM_JOINT0: 0.261799
      LARM_JOINT1: 0.174533
      LARM_JOINT3: -0.523599
      LARM_JOINT6: 0.174533
default_posture: half_sitting
