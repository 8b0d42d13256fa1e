# ramp_20.yaml mirrored along x (issue 17, a variation): a 0.7 m platform, then a 20 deg ramp
# (friction 0.8) down to the floor along +x. The ramp's top face runs from (0, 0.7) on the
# platform edge to (1.9232, 0) on the floor (box pitched by +20 deg about y).
obstacles:
  - name: floor                          # top face at z = 0, x in [-2.0, 4.0]
    box: {size: [6.0, 1.6, 0.1]}
    pose: {xyz: [1.0, 0, -0.05]}
  - name: platform                       # x in [-1.5, 0], top at 0.7
    box: {size: [1.5, 1.2, 0.7]}
    pose: {xyz: [-0.75, 0, 0.35]}
  - name: ramp
    box: {size: [2.0467, 1.2, 0.1]}
    pose: {xyz: [0.9445, 0, 0.3030], rpy: [0, 0.3490659, 0]}
    friction: 0.8
