# Issue 17, the paper-era mesh: HRP-2 gets out of the utility vehicle of polaris.stl
# (hpp-environments; data/scenes/paper_polaris.yaml finds it on the package search path, README
# "Real robots and scenes"), legs and both arms (manipulability), as
# hrp2_car_egress.yaml. It starts standing in the footwell (floor z ~ 0.47) facing the door (-y),
# steps out onto the platform beside the car (z 0.37), turns to +x and walks down the two steps
# (z 0.22, 0.12) to the ground. The peer demo starts seated at (0.3, -0.32, 1.0); a seated start
# is not modelled here.
name: hrp2_paper_polaris
robot: ../robots/hrp2/hrp2.yaml
scene: ../scenes/paper_polaris.yaml
limbs: [rleg, lleg, rarm, larm]
heuristics: {rleg: manipulability, lleg: manipulability, rarm: manipulability, larm: manipulability}
required_limbs: [rleg, lleg]
surface_filters:
  rleg: {max_angle_deg: 30}
  lleg: {max_angle_deg: 30}
start:
  root: {xyz: [0.42, -0.3, 1.1187], rpy: [0, 0, -1.5707963]}   # half-sitting in the footwell, facing -y
goal:
  root: {xyz: [1.55, -1.1, 0.6487]}                            # on the ground past the steps, facing +x
bounds:
  position: {min: [0.2, -1.35, 0.55], max: [1.7, -0.2, 1.2]}
  rpy: {min: [-0.1, -0.1, -1.75], max: [0.1, 0.1, 0.2]}
parameters:
  scale: 1.2
  step: 0.05
  friction: 0.5
  robustness: 0
  samples: 10000
  seed: 0
  max_tries: 8
  # The egress is a long guide over four floor levels (footwell 0.47, platform 0.37, steps 0.22
  # and 0.12, ground): P2 repairs many keys where the root is too high above the next floor
  # (legs at full stretch); the default 6 repaired keys per guide ended most guides.
  key_repairs: 40
  # The door is a narrow passage for W0 at s = 1.2 (the head box between the roof pillar and
  # the seat back): a guide takes up to ~20 s on some seeds.
  guide_time_limit: 20
