# Paper scenario 6 (Tonneau et al., T-RO 2018, Section VIII): replanning. HRP-2 walks a long
# course with its feet and right arm (h_w feet, EFORT arm), robustness threshold 2 (r in
# newtons, docs/problem-format.md). During execution the scene is edited three times and a
# new plan is computed from the current state each time (`edits`, docs/problem-format.md):
# a stair is added, the stepping stones are removed, part of the final staircase is deleted.
# The paper gives no success rate or timing for this scenario (Tables II-IV do not list it).
name: hrp2_replanning
robot: ../robots/hrp2/hrp2.yaml
scene: ../scenes/hrp2_replanning.yaml
limbs: [rleg, lleg, rarm]
heuristics: {rleg: manipulability, lleg: manipulability, rarm: efort}
required_limbs: [rleg, lleg]
surface_filters:
  rleg: {max_angle_deg: 30}
  lleg: {max_angle_deg: 30}
start:
  root: {xyz: [0.0, 0.0, 0.6487]}
goal:
  root: {xyz: [5.1, -0.15, 1.0987]}     # on the landing (top at 0.45)
bounds:
  position: {min: [-0.5, -0.45, 0.55], max: [5.4, 0.45, 1.2]}
  rpy: {min: [-0.1, -0.1, -0.3], max: [0.1, 0.1, 0.3]}
parameters:
  scale: 1.2
  step: 0.15
  friction: 0.5
  robustness: 2
  samples: 10000
  seed: 0
# The story (acyclic plan runs it all and writes plan.json, plan.edit1.json, ...): each edit is
# applied when the current plan reaches the first state whose root x >= `at.x`, and a new plan
# is computed from that state; the executed prefix is kept.
edits:
  - name: stair_added                   # a 10 cm stair appears on the way, x in [1.5, 2.0]
    at: {x: 0.6}
    add:
      - name: new_stair
        box: {size: [0.5, 1.0, 0.10]}
        pose: {xyz: [1.75, 0, 0.05]}
  - name: stones_removed                # the stepping stones are taken away
    at: {x: 2.05}
    remove: [stone1, stone2, stone3]
  - name: staircase_cut                 # the left half of the first two steps is deleted
    at: {x: 3.45}
    remove: [step1_left, step2_left]
