# Issue 17, a variation: HyQ walks DOWN a 20 deg ramp (friction 0.8) from a 0.7 m platform to the
# floor, data/scenes/ramp_20_down.yaml (hyq_ramp_20.yaml the other way; nose-down pitch allowed
# up to 0.6 rad), robustness threshold 5.
name: hyq_ramp_20_down
robot: ../robots/hyq/hyq.yaml
scene: ../scenes/ramp_20_down.yaml
limbs: [lf, rf, lh, rh]
heuristics: {lf: manipulability, rf: manipulability, lh: manipulability, rh: manipulability}
surface_filters:
  lf: {max_angle_deg: 45}
  rf: {max_angle_deg: 45}
  lh: {max_angle_deg: 45}
  rh: {max_angle_deg: 45}
start:
  root: {xyz: [-0.8, 0.0, 1.29257]}    # standing on the platform
goal:
  root: {xyz: [2.8, 0.0, 0.59257]}     # standing on the floor
bounds:
  position: {min: [-1.3, -0.3, 0.45], max: [3.3, 0.3, 1.45]}
  rpy: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.6, 0.3]}
parameters:
  scale: 1.0
  step: 0.15
  friction: 0.5
  robustness: 5
  terrain_orientation: true           # the trunk pitched like the ramp (docs/reachability.md)
  samples: 10000
  seed: 0
