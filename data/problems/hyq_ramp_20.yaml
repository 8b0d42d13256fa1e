# Issue 17: HyQ walks up a 20 deg ramp (friction 0.8) onto a 0.7 m platform, on its four legs
# (manipulability heuristic), robustness threshold 5 (r in newtons, docs/problem-format.md).
# Scene: data/scenes/ramp_20.yaml. The trunk may pitch nose-up by up to 0.6 rad.
name: hyq_ramp_20
robot: ../robots/hyq/hyq.yaml
scene: ../scenes/ramp_20.yaml
limbs: [lf, rf, lh, rh]
heuristics: {lf: manipulability, rf: manipulability, lh: manipulability, rh: manipulability}
surface_filters:
  lf: {max_angle_deg: 45}
  rf: {max_angle_deg: 45}
  lh: {max_angle_deg: 45}
  rh: {max_angle_deg: 45}
start:
  root: {xyz: [-0.5, 0.0, 0.59257]}    # standing height on the floor
goal:
  root: {xyz: [3.2232, 0.0, 1.29257]}     # standing on the platform (top at 0.7)
bounds:
  position: {min: [-1.0, -0.3, 0.45], max: [3.7232, 0.3, 1.45]}
  rpy: {min: [-0.3, -0.6, -0.3], max: [0.3, 0.3, 0.3]}
parameters:
  scale: 1.0
  step: 0.15
  friction: 0.5
  robustness: 5
  terrain_orientation: true           # the trunk pitched like the ramp (docs/reachability.md)
  samples: 10000
  seed: 0
