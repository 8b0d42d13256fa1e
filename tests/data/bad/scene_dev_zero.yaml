robot: ../../../data/robots/hrp2/hrp2.yaml
scene: /dev/zero
start: {root: {xyz: [0, 0, 0.6487]}}
goal: {root: {xyz: [2.1, 0, 1.0987]}}
