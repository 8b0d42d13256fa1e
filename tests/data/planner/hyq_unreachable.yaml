# HyQ on a flat floor; the goal stands on top of a 2 m tall block no leg can climb: the goal
# itself is valid (the legs touch the block's top), but no guide joins it to the start, so the
# planner searches until its time limit (tests/app/test_time_limit.cpp).
name: hyq_unreachable
robot: ../../../data/robots/hyq/hyq.yaml
obstacles:
  - name: floor
    box: {size: [6, 4, 0.1]}
    pose: {xyz: [0, 0, -0.05]}
  - name: block
    box: {size: [1, 1, 2]}
    pose: {xyz: [1.5, 0, 1]}
surface_filters:   # feet only on near-horizontal surfaces: the block's sides hold nothing
  lf: {max_angle_deg: 30}
  rf: {max_angle_deg: 30}
  lh: {max_angle_deg: 30}
  rh: {max_angle_deg: 30}
start: {root: {xyz: [0, 0, 0.59257]}}
goal: {root: {xyz: [1.5, 0, 2.59257]}}
bounds:
  position: {min: [-1, -1, 0.3], max: [2.5, 1, 3]}
  rpy: {min: [-0.2, -0.2, -0.3], max: [0.2, 0.2, 0.3]}
parameters:
  samples: 3000
  time_limit: 60
