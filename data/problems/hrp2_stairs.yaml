# Paper scenario 3 (Tonneau et al., T-RO 2018, Section VIII): HRP-2 climbs three 15 cm steps
# with a handrail on its right, using both feet and the right arm. Heuristics: manipulability
# (h_w) for the feet, EFORT for the arm. Format: docs/problem-format.md.
name: hrp2_stairs
robot: ../robots/hrp2/hrp2.yaml
scene: ../scenes/stairs.yaml
limbs: [rleg, lleg, rarm]
heuristics: {rleg: manipulability, lleg: manipulability, rarm: efort}
required_limbs: [rleg, lleg]          # both leg volumes must touch a support (eq. 5 option)
surface_filters:                      # legs only on near-horizontal surfaces; the hand anywhere
  rleg: {max_angle_deg: 30}
  lleg: {max_angle_deg: 30}
start:
  root: {xyz: [0.0, 0.0, 0.6487]}     # half-sitting height above the floor (FACTS 2.8)
goal:
  root: {xyz: [2.1, 0.0, 1.0987]}     # on the landing (top at 0.45 m)
bounds:
  position: {min: [-0.5, -0.5, 0.55], max: [2.6, 0.5, 1.2]}
  rpy: {min: [-0.1, -0.1, -0.3], max: [0.1, 0.1, 0.3]}   # keep the humanoid upright
parameters:
  scale: 1.2                          # s* of Table I
  step: 0.15                          # the torso moves ~15 cm between postures
  friction: 0.5
  robustness: 0                       # no threshold in the paper for this scenario
  samples: 10000
  seed: 0
