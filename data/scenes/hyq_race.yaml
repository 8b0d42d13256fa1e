# Scene of the paper's scenario 5 (Tonneau et al. 2018, Section VIII): HyQ's obstacle race:
# cross a 55 cm wide hole, then a 25 cm wide bridge. Platforms are 0.5 m thick boxes whose top
# is z = 0 (the holes are 0.5 m deep pits, nothing to stand on inside: a pit floor at z = -0.5
# is far below the feet's reach from the platforms).
obstacles:
  - name: start_platform                 # x in [-1.5, 0.5]
    box: {size: [2.0, 2.0, 0.5]}
    pose: {xyz: [-0.5, 0, -0.25]}
  - name: middle_platform                # x in [1.05, 2.05]: the hole x in [0.5, 1.05] is 55 cm wide
    box: {size: [1.0, 2.0, 0.5]}
    pose: {xyz: [1.55, 0, -0.25]}
  - name: bridge                         # x in [2.05, 3.55], 25 cm wide, top at z = 0
    box: {size: [1.5, 0.25, 0.5]}
    pose: {xyz: [2.8, 0, -0.25]}
  - name: end_platform                   # x in [3.55, 5.0]
    box: {size: [1.45, 2.0, 0.5]}
    pose: {xyz: [4.275, 0, -0.25]}
  - name: pit_floor
    box: {size: [6.5, 2.0, 0.1]}
    pose: {xyz: [1.75, 0, -0.55]}
    contact: false
