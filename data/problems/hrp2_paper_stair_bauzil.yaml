# Issue 17, the paper-era mesh: HRP-2 climbs stair_bauzil.stl of hpp-environments (four 15 cm
# treads up to a platform at 0.6 m) with a handrail added on its right
# (data/scenes/paper_stair_bauzil.yaml: the mesh is found on the package search path, README
# "Real robots and scenes"). Feet (manipulability) and right hand (EFORT), as
# hrp2_stairs.yaml. The start is the peer demo's (0.1, -0.82) moved back by 10 cm so that the
# toes stay on the ground slab (which ends at x = 0.17).
name: hrp2_paper_stair_bauzil
robot: ../robots/hrp2/hrp2.yaml
scene: ../scenes/paper_stair_bauzil.yaml
limbs: [rleg, lleg, rarm]
heuristics: {rleg: manipulability, lleg: manipulability, rarm: efort}
required_limbs: [rleg, lleg]
surface_filters:
  rleg: {max_angle_deg: 30}
  lleg: {max_angle_deg: 30}
start:
  root: {xyz: [0.0, -0.82, 0.6487]}    # half-sitting on the ground slab (top z = 0)
goal:
  root: {xyz: [2.2, -0.82, 1.2487]}    # on the platform (top z = 0.6)
bounds:
  position: {min: [-0.4, -1.0, 0.55], max: [2.6, -0.6, 1.35]}
  rpy: {min: [-0.1, -0.1, -0.3], max: [0.1, 0.1, 0.3]}
parameters:
  scale: 1.2
  step: 0.15
  friction: 0.5
  robustness: 0
  samples: 10000
  seed: 0
