obstacles:
  - {name: a, box: {size: [1, 1, 1]}, cylinder: {radius: 1, length: 1}}
