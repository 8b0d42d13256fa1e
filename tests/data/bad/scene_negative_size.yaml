obstacles:
  - {name: a, box: {size: [1, -1, 1]}}
