# Four 20 cm steps with a handrail on the right (issue 17), for HRP-2 (feet + right arm): the
# stairs of stairs.yaml with 20 cm risers instead of 15 cm and one more step. Steps are 30 cm
# deep and 1 m wide; the fourth is a 1 m landing at 0.8 m.
obstacles:
  - name: floor
    box: {size: [6, 4, 0.1]}
    pose: {xyz: [1, 0, -0.05]}           # top face at z = 0
  - name: step1                          # x in [1.0, 1.3], top at 0.20
    box: {size: [0.3, 1.0, 0.20]}
    pose: {xyz: [1.15, 0, 0.10]}
  - name: step2                          # x in [1.3, 1.6], top at 0.40
    box: {size: [0.3, 1.0, 0.40]}
    pose: {xyz: [1.45, 0, 0.20]}
  - name: step3                          # x in [1.6, 1.9], top at 0.60
    box: {size: [0.3, 1.0, 0.60]}
    pose: {xyz: [1.75, 0, 0.30]}
  - name: step4                          # landing: x in [1.9, 2.9], top at 0.80
    box: {size: [1.0, 1.0, 0.80]}
    pose: {xyz: [2.4, 0, 0.40]}
  # Handrail 10 cm outside the steps, parallel to the stair slope (0.2 / 0.3), 0.9 m above the
  # floor at x = 0.85 and 0.9 m above the landing at x = 2.05: from (0.85, -0.6, 0.9) to
  # (2.05, -0.6, 1.7), a cylinder along its z axis pitched by atan2(1.2, 0.8) about y.
  - name: handrail
    cylinder: {radius: 0.02, length: 1.44222}
    pose: {xyz: [1.45, -0.6, 1.3], rpy: [0, 0.9827937, 0]}
    friction: 0.8
  - name: handrail_post1
    cylinder: {radius: 0.025, length: 0.9}
    pose: {xyz: [0.85, -0.6, 0.45]}
    contact: false
  - name: handrail_post2
    cylinder: {radius: 0.025, length: 1.7}
    pose: {xyz: [2.05, -0.6, 0.85]}
    contact: false
