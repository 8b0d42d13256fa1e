robot: ../../../data/robots/hrp2/hrp2.yaml
scene: ../../../data/scenes/stairs.yaml
start: {configuration: {joints: {RLEG_JOINT3: 3.5}}}
goal: {root: {xyz: [2.1, 0, 1.0987]}}
