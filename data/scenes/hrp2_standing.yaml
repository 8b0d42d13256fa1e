# Scene of the paper's scenario 1 (Tonneau et al. 2018, Section VIII): HRP-2 stands up from a
# bent posture using a wall as support, then climbs a 25 cm step. The robot starts crouched near
# the origin facing +x between two walls (a 1 m wide corridor, so either hand can push on a
# wall); the step is 25 cm high and 0.9 m deep.
obstacles:
  - name: floor
    box: {size: [4, 3, 0.1]}
    pose: {xyz: [0.5, 0, -0.05]}        # top face at z = 0
  - name: wall_left                      # inner face at y = +0.5, 1.6 m high
    box: {size: [2.6, 0.1, 1.6]}
    pose: {xyz: [0.6, 0.55, 0.8]}
  - name: wall_right                     # inner face at y = -0.5
    box: {size: [2.6, 0.1, 1.6]}
    pose: {xyz: [0.6, -0.55, 0.8]}
  - name: step                           # x in [0.7, 1.6], top at 0.25 (the paper's 25 cm step)
    box: {size: [0.9, 1.0, 0.25]}
    pose: {xyz: [1.15, 0, 0.125]}
