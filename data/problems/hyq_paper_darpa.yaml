# Issue 17, the paper-era mesh: HyQ crosses the DRC-style rubble of darpa.stl (hpp-environments;
# data/scenes/paper_darpa.yaml finds it on the package search path, README "Real robots
# and scenes"). The peer demo's set-up: root from (-2, 0) to (3, 0) (our
# standing height 0.59257 instead of its 0.63), robustness 5, feet on surfaces within 45 deg of
# vertical; its rotation bounds (roll +-0.4, pitch +-0.3, yaw +-0.3).
name: hyq_paper_darpa
robot: ../robots/hyq/hyq.yaml
scene: ../scenes/paper_darpa.yaml
limbs: [lf, rf, lh, rh]
heuristics: {lf: manipulability, rf: manipulability, lh: manipulability, rh: manipulability}
surface_filters:
  lf: {max_angle_deg: 45}
  rf: {max_angle_deg: 45}
  lh: {max_angle_deg: 45}
  rh: {max_angle_deg: 45}
start:
  root: {xyz: [-2.0, 0.0, 0.59257]}
goal:
  root: {xyz: [3.0, 0.0, 0.59257]}
bounds:
  position: {min: [-2.5, -0.3, 0.45], max: [3.5, 0.2, 1.0]}
  rpy: {min: [-0.4, -0.3, -0.3], max: [0.4, 0.3, 0.3]}
parameters:
  scale: 1.0
  step: 0.15
  friction: 0.5
  robustness: 5
  terrain_orientation: true           # the trunk tilted like the blocks under the legs
  trunk_limb_links: 2                 # W0 with the hip assemblies and upper legs: knees clear of the blocks
  samples: 10000
  seed: 0
