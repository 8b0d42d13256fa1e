# Issue 17: HRP-2 steps over a 30 cm gap between two platforms (x in [0.5, 0.8]) with a wall on
# its right (face at y = -0.45) to lean on with the right hand. Feet: manipulability heuristic,
# right arm: EFORT (as hrp2_stairs). Scene: data/scenes/gap_30.yaml.
name: hrp2_gap_30
robot: ../robots/hrp2/hrp2.yaml
scene: ../scenes/gap_30.yaml
limbs: [rleg, lleg, rarm]
heuristics: {rleg: manipulability, lleg: manipulability, rarm: efort}
required_limbs: [rleg, lleg]
surface_filters:
  rleg: {max_angle_deg: 30}
  lleg: {max_angle_deg: 30}
start:
  root: {xyz: [0.0, 0.0, 0.6487]}      # half-sitting on the start platform
goal:
  root: {xyz: [1.5, 0.0, 0.6487]}      # half-sitting on the end platform
bounds:
  position: {min: [-0.4, -0.2, 0.5], max: [1.9, 0.25, 0.8]}
  rpy: {min: [-0.1, -0.1, -0.3], max: [0.1, 0.1, 0.3]}
parameters:
  scale: 1.2
  step: 0.15
  friction: 0.5
  robustness: 0
  samples: 10000
  seed: 0
