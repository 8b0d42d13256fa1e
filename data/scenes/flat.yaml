# Flat ground: a 10 m x 10 m floor whose top face is the plane z = 0.
obstacles:
  - name: floor
    box: {size: [10, 10, 0.1]}
    pose: {xyz: [0, 0, -0.05]}
