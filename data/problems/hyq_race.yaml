# Paper scenario 5 (Tonneau et al., T-RO 2018, Section VIII): HyQ crosses a 55 cm wide hole,
# then a 25 cm wide bridge, on its four legs with the manipulability heuristic (h_w) and a
# robustness threshold of 10 (r in newtons, as the paper's thresholds; docs/problem-format.md).
# Paper figures: Table II success 88 %; Table III 92.4 / 0.15 / 7.45 % (success / kinematic /
# equilibrium); Table IV 134 states, total 1436 / 3343 / 41446 ms, 25 ms per step.
name: hyq_race
robot: ../robots/hyq/hyq.yaml
scene: ../scenes/hyq_race.yaml
limbs: [lf, rf, lh, rh]
heuristics: {lf: manipulability, rf: manipulability, lh: manipulability, rh: manipulability}
surface_filters:
  lf: {max_angle_deg: 45}
  rf: {max_angle_deg: 45}
  lh: {max_angle_deg: 45}
  rh: {max_angle_deg: 45}
start:
  root: {xyz: [-0.6, 0.0, 0.59257]}    # standing height on the start platform
goal:
  root: {xyz: [4.3, 0.0, 0.59257]}     # on the end platform, past the bridge
bounds:
  position: {min: [-1.0, -0.4, 0.45], max: [4.6, 0.4, 0.75]}
  rpy: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
parameters:
  scale: 1.0
  step: 0.15                           # the paper's HyQ step (0.06 until the shank fix; at 0.15: 1000/1000 seeds solved and verified, docs/results.md)
  friction: 0.5
  robustness: 10
  samples: 10000
  seed: 0
  time_limit: 120
