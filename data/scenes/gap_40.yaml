# A 40 cm gap between two platforms with a wall beside it to lean on (issue 17), for HRP-2 with
# its legs and right arm. The platforms are 0.5 m thick, tops at z = 0; the gap x in
# [0.5, 0.9] is a pit (its floor, 0.5 m down, is no contact surface). The wall runs along the
# robot's right (-y) side, its face at y = -0.45, from x = -0.5 to 2.0, 1.6 m high.
obstacles:
  - name: start_platform                 # x in [-1.5, 0.5]
    box: {size: [2.0, 1.2, 0.5]}
    pose: {xyz: [-0.5, 0, -0.25]}
  - name: end_platform                   # x in [0.9, 2.9]
    box: {size: [2.0, 1.2, 0.5]}
    pose: {xyz: [1.9, 0, -0.25]}
  - name: pit_floor
    box: {size: [5.0, 1.2, 0.1]}
    pose: {xyz: [0.5, 0, -0.55]}
    contact: false
  - name: wall                           # face at y = -0.45
    box: {size: [2.5, 0.1, 1.6]}
    pose: {xyz: [0.75, -0.5, 0.8]}
    friction: 0.8
