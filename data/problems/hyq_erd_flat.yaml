# The unmodified example-robot-data HyQ (data/robots/example-robot-data/hyq.yaml) walking 2 m
# on flat ground. Needs example-robot-data on the package search path, e.g.
#   ROS_PACKAGE_PATH=/path/to/folder/holding/example-robot-data acyclic plan data/problems/hyq_erd_flat.yaml
# Parameters as the shipped HyQ's (hyq_rubble.yaml): a user's first guess.
name: hyq_erd_flat
robot: ../robots/example-robot-data/hyq.yaml
scene: ../scenes/flat.yaml
start:
  root: {xyz: [0.0, 0.0, 0.5926]}    # `acyclic info`: the root height that puts the feet on z = 0
goal:
  root: {xyz: [2.0, 0.0, 0.5926]}
bounds:
  position: {min: [-0.5, -0.5, 0.45], max: [2.5, 0.5, 0.8]}
  rpy: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
parameters:
  scale: 1.0
  step: 0.15
  robustness: {fraction_of_weight: 0.005}   # 4.3 N for HyQ's 86.8 kg
  seed: 0
