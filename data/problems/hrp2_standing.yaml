# Paper scenario 1 (Tonneau et al., T-RO 2018, Section VIII): HRP-2 stands up from a bent
# posture using a wall as support, then climbs a 25 cm step, with both feet and both hands;
# manipulability (h_w) for the feet, EFORT for the hands; no robustness threshold.
# Paper figures: Table II success 68 %; Table III 87.8 / 6.1 / 6.1 % (success / kinematic /
# equilibrium); Table IV 24 states, total 371 / 2257 / 7671 ms, 94 ms per step.
name: hrp2_standing
robot: ../robots/hrp2/hrp2.yaml
scene: ../scenes/hrp2_standing.yaml
limbs: [rleg, lleg, rarm, larm]
heuristics: {rleg: manipulability, lleg: manipulability, rarm: efort, larm: efort}
required_limbs: [rleg, lleg]
surface_filters:
  rleg: {max_angle_deg: 30}
  lleg: {max_angle_deg: 30}
start:
  # Crouched and bent forward: hips -45 deg, knees 90 deg, ankles -45 deg (soles flat on the floor
  # 0.529 m below the root: 2 x 0.3 cos 45 deg + 0.105), chest pitched forward by 0.4 rad.
  configuration:
    posture: half_sitting
    root: {xyz: [0.0, 0.0, 0.529264]}
    joints:
      RLEG_JOINT2: -0.785398
      RLEG_JOINT3: 1.570796
      RLEG_JOINT4: -0.785398
      LLEG_JOINT2: -0.785398
      LLEG_JOINT3: 1.570796
      LLEG_JOINT4: -0.785398
      CHEST_JOINT1: 0.4
goal:
  root: {xyz: [1.15, 0.0, 0.8987]}      # half-sitting height on the step (top at 0.25)
bounds:
  position: {min: [-0.3, -0.3, 0.5], max: [1.5, 0.3, 1.0]}
  rpy: {min: [-0.1, -0.1, -0.3], max: [0.1, 0.1, 0.3]}
parameters:
  scale: 1.2                            # s* of Table I
  step: 0.15                            # the torso moves ~15 cm between postures
  friction: 0.5
  robustness: 0
  samples: 10000
  seed: 0
