# The unmodified example-robot-data Talos (data/robots/example-robot-data/talos.yaml, soles on
# the URDF's own left_sole_link / right_sole_link) walking 2 m on flat ground on its two legs.
# Needs example-robot-data on the package search path, e.g.
#   ROS_PACKAGE_PATH=/path/to/folder/holding/example-robot-data acyclic plan data/problems/talos_flat.yaml
# Parameters as the shipped HRP-2's (hrp2_stairs.yaml).
name: talos_flat
robot: ../robots/example-robot-data/talos.yaml
scene: ../scenes/flat.yaml
limbs: [rleg, lleg]
required_limbs: [rleg, lleg]   # both leg volumes touch the scene (eq. 5): a biped never stands on one volume
surface_filters:
  rleg: {max_angle_deg: 30}
  lleg: {max_angle_deg: 30}
start:
  root: {xyz: [0.0, 0.0, 1.01927]}   # the SRDF's half_sitting: soles on z = 0 (`acyclic info`)
goal:
  root: {xyz: [2.0, 0.0, 1.01927]}
bounds:
  position: {min: [-0.5, -0.5, 0.9], max: [2.5, 0.5, 1.1]}
  rpy: {min: [-0.1, -0.1, -0.3], max: [0.1, 0.1, 0.3]}   # keep the humanoid upright
parameters:
  scale: 1.2
  step: 0.15
  robustness: 0
  seed: 0
