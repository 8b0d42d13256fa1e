# Scene of the paper's scenario 6 (Tonneau et al. 2018, Section VIII): a long course for HRP-2
# (feet and right arm) along +x: flat floor, stepping stones, then a final staircase of three
# 15 cm steps with a handrail on the right (the stairs of scenario 3, 3 m further). The edits
# applied during execution (data/problems/hrp2_replanning.yaml) add a stair before the stones,
# remove the stones and delete the left half of the staircase's first two steps. The steps are
# therefore split in a left (y > 0) and a right (y < 0) half.
obstacles:
  - name: floor
    box: {size: [7.5, 3, 0.1]}
    pose: {xyz: [2.5, 0, -0.05]}          # top face at z = 0
  - name: stone1                           # stepping stones, 5 cm high, x in [2.4, 3.45]
    box: {size: [0.3, 0.35, 0.05]}
    pose: {xyz: [2.55, 0.1, 0.025]}
  - name: stone2
    box: {size: [0.3, 0.35, 0.05]}
    pose: {xyz: [2.9, -0.1, 0.025]}
  - name: stone3
    box: {size: [0.3, 0.35, 0.05]}
    pose: {xyz: [3.25, 0.1, 0.025]}
  - name: step1_left                       # x in [4.0, 4.3], top at 0.15
    box: {size: [0.3, 0.5, 0.15]}
    pose: {xyz: [4.15, 0.25, 0.075]}
  - name: step1_right
    box: {size: [0.3, 0.5, 0.15]}
    pose: {xyz: [4.15, -0.25, 0.075]}
  - name: step2_left                       # x in [4.3, 4.6], top at 0.30
    box: {size: [0.3, 0.5, 0.30]}
    pose: {xyz: [4.45, 0.25, 0.15]}
  - name: step2_right
    box: {size: [0.3, 0.5, 0.30]}
    pose: {xyz: [4.45, -0.25, 0.15]}
  - name: landing                          # x in [4.6, 5.6], top at 0.45
    box: {size: [1.0, 1.0, 0.45]}
    pose: {xyz: [5.1, 0, 0.225]}
  - name: handrail                         # as in stairs.yaml, shifted by 3 m along x
    cylinder: {radius: 0.02, length: 1.00623}
    pose: {xyz: [4.3, -0.6, 1.175], rpy: [0, 1.1071487, 0]}
    friction: 0.8
  - name: handrail_post1
    cylinder: {radius: 0.025, length: 0.95}
    pose: {xyz: [3.85, -0.6, 0.475]}
    contact: false
  - name: handrail_post2
    cylinder: {radius: 0.025, length: 1.40}
    pose: {xyz: [4.75, -0.6, 0.70]}
    contact: false
