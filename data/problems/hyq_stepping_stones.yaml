# Issue 17: HyQ crosses a pit on tilted 25 cm stepping stones (data/scenes/stepping_stones.yaml),
# four legs, manipulability heuristic, robustness threshold 10 (as hyq_race).
name: hyq_stepping_stones
robot: ../robots/hyq/hyq.yaml
scene: ../scenes/stepping_stones.yaml
limbs: [lf, rf, lh, rh]
heuristics: {lf: manipulability, rf: manipulability, lh: manipulability, rh: manipulability}
surface_filters:
  lf: {max_angle_deg: 45}
  rf: {max_angle_deg: 45}
  lh: {max_angle_deg: 45}
  rh: {max_angle_deg: 45}
start:
  root: {xyz: [-0.7, 0.0, 0.59257]}
goal:
  root: {xyz: [2.5, 0.0, 0.59257]}
bounds:
  position: {min: [-1.0, -0.3, 0.45], max: [3.0, 0.3, 0.8]}
  rpy: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
parameters:
  scale: 1.0
  step: 0.15
  friction: 0.5
  robustness: 10
  samples: 10000
  seed: 0
