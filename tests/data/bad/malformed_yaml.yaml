robot: [unclosed
scene: x
