# Issue 17: HRP-2 climbs four 20 cm steps with a handrail on its right (data/scenes/steps_20_rail.yaml),
# feet (manipulability) and right hand (EFORT): hrp2_stairs.yaml with higher and more steps.
name: hrp2_steps_20
robot: ../robots/hrp2/hrp2.yaml
scene: ../scenes/steps_20_rail.yaml
limbs: [rleg, lleg, rarm]
heuristics: {rleg: manipulability, lleg: manipulability, rarm: efort}
required_limbs: [rleg, lleg]
surface_filters:
  rleg: {max_angle_deg: 30}
  lleg: {max_angle_deg: 30}
start:
  root: {xyz: [0.0, 0.0, 0.6487]}      # half-sitting on the floor
goal:
  root: {xyz: [2.4, 0.0, 1.4487]}      # on the landing (top at 0.8)
bounds:
  position: {min: [-0.5, -0.5, 0.55], max: [2.8, 0.5, 1.6]}
  rpy: {min: [-0.1, -0.1, -0.3], max: [0.1, 0.1, 0.3]}
parameters:
  scale: 1.2
  step: 0.15
  friction: 0.5
  robustness: 0
  samples: 10000
  seed: 0
