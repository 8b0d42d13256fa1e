# HyQ standing on a flat floor: the problem of the hand-built plan of tests/planner/plan_fixture.hpp.
name: hyq_flat
robot: ../../../data/robots/hyq/hyq.yaml
obstacles:
  - name: floor
    box: {size: [4, 4, 0.1]}
    pose: {xyz: [0, 0, -0.05]}
start: {root: {xyz: [0, 0, 0.59257]}}
goal: {root: {xyz: [0, 0, 0.59257]}}
bounds:
  position: {min: [-2, -2, 0], max: [2, 2, 1.5]}
