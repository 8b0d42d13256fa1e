# A 25 deg ramp up to a 0.7 m platform (issue 17), for HyQ: ramp_20.yaml with a steeper ramp.
# Its top face runs from (0.5, 0) on the floor to (2.0012, 0.7) on the platform edge; friction
# 0.8 on the ramp (tan 25 deg = 0.47 is above 0.5's margin for any robust stance).
obstacles:
  - name: floor                          # top face at z = 0, x in [-1.5, 4.5]
    box: {size: [6.0, 1.6, 0.1]}
    pose: {xyz: [1.5, 0, -0.05]}
  - name: ramp                           # 0.7 / sin 25 deg = 1.6563 m long
    box: {size: [1.6563, 1.2, 0.1]}
    pose: {xyz: [1.2717, 0, 0.3047], rpy: [0, -0.4363323, 0]}
    friction: 0.8
  - name: platform                       # x in [2.0012, 3.5012], top at 0.7
    box: {size: [1.5, 1.2, 0.7]}
    pose: {xyz: [2.7512, 0, 0.35]}
