obstacles:
  - {name: a, box: {size: [1e300, 1, 1]}}
