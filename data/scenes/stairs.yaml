# Stairs of the paper's scenario 3 (Tonneau et al. 2018, Section VIII): three 15 cm steps
# with a handrail on the right. The robot starts near the origin facing +x, so its right is
# -y. Steps are 30 cm deep and 1 m wide; the third step is a 1 m landing.
obstacles:
  - name: floor
    box: {size: [6, 4, 0.1]}
    pose: {xyz: [1, 0, -0.05]}          # top face at z = 0
  - name: step1                          # x in [1.0, 1.3], top at 0.15
    box: {size: [0.3, 1.0, 0.15]}
    pose: {xyz: [1.15, 0, 0.075]}
  - name: step2                          # x in [1.3, 1.6], top at 0.30
    box: {size: [0.3, 1.0, 0.30]}
    pose: {xyz: [1.45, 0, 0.15]}
  - name: step3                          # landing: x in [1.6, 2.6], top at 0.45
    box: {size: [1.0, 1.0, 0.45]}
    pose: {xyz: [2.1, 0, 0.225]}
  # Handrail 10 cm outside the steps, parallel to the stair slope (0.15 / 0.3) and 0.875 m
  # above the step nosings, from (0.85, -0.6, 0.95) to (1.75, -0.6, 1.40): a cylinder along
  # its z axis pitched by atan2(0.9, 0.45) about y.
  - name: handrail
    cylinder: {radius: 0.02, length: 1.00623}
    pose: {xyz: [1.3, -0.6, 1.175], rpy: [0, 1.1071487, 0]}
    friction: 0.8                        # gripped by the hand
  - name: handrail_post1                 # posts only hold the rail: not contact surfaces
    cylinder: {radius: 0.025, length: 0.95}
    pose: {xyz: [0.85, -0.6, 0.475]}
    contact: false
  - name: handrail_post2                 # beside the landing, from the floor
    cylinder: {radius: 0.025, length: 1.40}
    pose: {xyz: [1.75, -0.6, 0.70]}
    contact: false
