robot: ../../../data/robots/hrp2/hrp2.yaml
scene: ../../../data/scenes/stairs.yaml
start: {root: {[z:yx 0, 0, 0.6487]}}
goal: {oot: {xyz: [2.1, 0, 1.0987]}}
bounds: {position: {min: [1, -1, 0.5], max: [3, 1, 1.2]}}
