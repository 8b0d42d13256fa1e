robot: ../../../data/robots/hrp2/hrp2.yaml
scene: ../../../data/scenes/stairs.yaml
start: {configuration: {joints: {KNEE_JOINT9: 0.1}}}
goal: {root: {xyz: [2.1, 0, 1.0987]}}
