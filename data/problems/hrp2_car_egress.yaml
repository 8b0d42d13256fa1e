# Paper scenario 2 (Tonneau et al., T-RO 2018, Section VIII): HRP-2 gets out of a DRC-style
# utility vehicle (seat, floor, door frame, roof) with all four limbs and the manipulability
# heuristic (h_w) for each; the torso moves about 3 cm between postures (the paper's small step
# in the car); no robustness threshold.
# Paper figures: Table II success 77 %; Table III 66.2 / 15.9 / 17.9 % (success / kinematic /
# equilibrium); Table IV 86 states, total 5834 / 31391 / 281000 ms, 365 ms per step.
name: hrp2_car_egress
robot: ../robots/hrp2/hrp2.yaml
scene: ../scenes/hrp2_car_egress.yaml
limbs: [rleg, lleg, rarm, larm]
heuristics: {rleg: manipulability, lleg: manipulability, rarm: manipulability, larm: manipulability}
required_limbs: [rleg, lleg]
surface_filters:
  rleg: {max_angle_deg: 30}
  lleg: {max_angle_deg: 30}
start:
  root: {xyz: [0.0, -0.15, 0.8987], rpy: [0, 0, 1.5707963]}   # standing on the cabin floor (top 0.25), facing the door
goal:
  root: {xyz: [0.0, 1.0, 0.57], rpy: [0, 0, 1.5707963]}       # on the ground outside, knees bent (half-sitting: 0.6487)
bounds:
  position: {min: [-0.4, -0.3, 0.55], max: [0.4, 1.4, 1.1]}
  rpy: {min: [-0.1, -0.1, 1.27], max: [0.1, 0.1, 1.87]}
parameters:
  scale: 1.2
  step: 0.03                            # the paper's 3 cm in the car
  friction: 0.5
  robustness: 0
  samples: 10000
  seed: 0
  max_tries: 8                          # intermediate states per key configuration (default 5): 29/30 seeds instead of 27/30
