robot: ../../../data/robots/hrp2/hrp2.yaml
scene: ../../../data/scenes/stairs.yaml
start: {root: {xyz: [0, 0, 0.6487]}}
goal: {root: {xyz: [2.1, 0, 1.0987]}}
start: {root: {xyz: [100, 0, 0.6487]}}
