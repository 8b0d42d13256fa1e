# A 20 deg ramp up to a 0.7 m platform (issue 17), for HyQ. The ramp is a 10 cm thick box pitched
# by -20 deg about y (its top face rises along +x, docs/scene-format.md poses); its top face runs
# from (0.5, 0) on the floor to (2.4232, 0.7) on the platform edge. 1.2 m wide. The ramp has a
# rubber-like friction of 0.8 (the problem's default 0.5 is 26.6 deg of friction cone, barely
# more than the slope: every stance on it would be at the edge of the cone).
obstacles:
  - name: floor                          # top face at z = 0, x in [-1.5, 4.5]
    box: {size: [6.0, 1.6, 0.1]}
    pose: {xyz: [1.5, 0, -0.05]}
  - name: ramp                           # 0.7 / sin 20 deg = 2.0467 m long
    box: {size: [2.0467, 1.2, 0.1]}
    pose: {xyz: [1.4787, 0, 0.3030], rpy: [0, -0.3490659, 0]}
    friction: 0.8
  - name: platform                       # x in [2.4232, 3.9232], top at 0.7
    box: {size: [1.5, 1.2, 0.7]}
    pose: {xyz: [3.1732, 0, 0.35]}
