# The unmodified example-robot-data HyQ (data/robots/example-robot-data/solo12.yaml) walking 2 m
# on flat ground. Needs example-robot-data on the package search path, e.g.
#   ROS_PACKAGE_PATH=/path/to/folder/holding/example-robot-data acyclic plan data/problems/solo12_flat.yaml
# Parameters as the shipped HyQ's (hyq_rubble.yaml): a user's first guess.
name: solo12_flat
robot: ../robots/example-robot-data/solo12.yaml
scene: ../scenes/flat.yaml
start:
  root: {xyz: [0.0, 0.0, 0.2319]}    # `acyclic info`: the root height that puts the feet on z = 0
goal:
  root: {xyz: [2.0, 0.0, 0.2319]}
bounds:
  position: {min: [-0.5, -0.5, 0.14], max: [2.5, 0.5, 0.32]}
  rpy: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
parameters:
  scale: 1.0
  step: 0.07                          # legs of 0.32 m: about half of HyQ's step
  robustness: {fraction_of_weight: 0.005}   # 0.12 N for Solo12 (2.5 kg)
  seed: 0
