robot: ../../../data/robots/hrp2/hrp2.yaml
scene: ../../../data/scenes/stairs.yaml
start: {root: {xyz: [1.45, 0, 0.2]}}
goal: {root: {xyz: [2.1, 0, 1.0987]}}
bounds: {position: {min: [-0.5, -0.5, 0.0], max: [2.6, 0.5, 1.2]}}
