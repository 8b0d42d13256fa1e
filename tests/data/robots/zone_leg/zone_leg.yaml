# One-leg robot of the contact-acceptance tests: a surface limb on the sole frame (a fixed
# child frame without geometry) and a point limb on the same frame.
urdf: zone_leg.urdf
limbs:
  - {name: sole, root_joint: hip, effector_frame: sole, contact_type: surface, sole_size: [0.2, 0.1], contact_zone: {radius: 0.08}}
reference_postures:
  standing:
    root: {xyz: [0, 0, 0.6495]}   # the foot box 0.5 mm into the floor
