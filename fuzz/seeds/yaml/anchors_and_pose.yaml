x: &a [1, 2]
y: *a
pose: {xyz: [1, 2, 3], rpy: [0, 0, 1]}
