# The unmodified example-robot-data Talos (soles on the URDF's own sole frames) climbing the
# three 15 cm steps of data/scenes/stairs.yaml (the HRP-2 scenario 3 set-up: feet with the
# manipulability heuristic, the right hand on the handrail with EFORT). Needs example-robot-data
# on the package search path, e.g.
#   ROS_PACKAGE_PATH=/path/to/folder/holding/example-robot-data acyclic plan data/problems/talos_stairs.yaml
name: talos_stairs
robot: ../robots/example-robot-data/talos.yaml
scene: ../scenes/stairs.yaml
limbs: [rleg, lleg, rarm]
heuristics: {rleg: manipulability, lleg: manipulability, rarm: efort}
required_limbs: [rleg, lleg]   # both leg volumes touch the scene (eq. 5): a biped never stands on one volume
surface_filters:
  rleg: {max_angle_deg: 30}
  lleg: {max_angle_deg: 30}
start:
  root: {xyz: [0.0, 0.0, 1.01927]}    # half_sitting on the floor
goal:
  root: {xyz: [2.1, 0.0, 1.46927]}    # on the landing (top at 0.45 m)
bounds:
  position: {min: [-0.5, -0.5, 0.9], max: [2.6, 0.5, 1.6]}
  rpy: {min: [-0.1, -0.1, -0.3], max: [0.1, 0.1, 0.3]}
parameters:
  scale: 1.2
  step: 0.15
  robustness: 0
  seed: 0
