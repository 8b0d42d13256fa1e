# The unmodified example-robot-data Solo12 crossing the hpp-environments rubble darpareduced.stl,
# the set-up of hpp-rbprm's HyQ demo (root x -2 -> 3, yaw within +-0.4, pitch and roll within
# +-0.3 rad; scenes README). Needs example-robot-data and hpp-environments on the package
# search path, e.g. ROS_PACKAGE_PATH=DIR1:DIR2 with
# DIR1 holding example-robot-data and DIR2 hpp-environments (README "Real robots and scenes").
name: solo12_darpareduced
robot: ../robots/example-robot-data/solo12.yaml
scene: ../scenes/darpareduced.yaml
surface_filters:                      # feet on surfaces within 45 deg of vertical
  fl: {max_angle_deg: 45}
  fr: {max_angle_deg: 45}
  hl: {max_angle_deg: 45}
  hr: {max_angle_deg: 45}
start:
  root: {xyz: [-2.0, 0.0, 0.2319]}   # standing height (`acyclic info`) on the floor before the rubble
goal:
  root: {xyz: [3.0, 0.0, 0.2319]}
bounds:
  position: {min: [-2.5, -1.0, 0.14], max: [3.5, 1.0, 0.6]}
  rpy: {min: [-0.3, -0.3, -0.4], max: [0.3, 0.3, 0.4]}
parameters:
  scale: 1.0
  step: 0.07
  robustness: {fraction_of_weight: 0.005}
  seed: 0
  # The rubble was made for HyQ (legs three times as long): more of Solo12's guides pass a block
  # its feet cannot reach around, so the search may discard more guides than the default 10.
  max_replans: 30
