# Scene of the paper's scenario 2 (Tonneau et al. 2018, Section VIII): HRP-2 gets out of a
# utility vehicle (DRC-style): a cabin floor 0.25 m above the ground, a seat behind the robot,
# a roof, a door opening on the +y side between two pillars with a grab bar, a running board
# below the door and the ground outside. The robot starts standing in the cabin facing +y (the
# door) and walks out to the ground. Dimensions are those of a small utility vehicle, not of
# the paper's mesh (not published).
obstacles:
  - name: ground
    box: {size: [4, 5, 0.1]}
    pose: {xyz: [0, 0.5, -0.05]}        # top face at z = 0
  - name: cabin_floor                    # y in [-0.7, 0.3], top at 0.25
    box: {size: [1.2, 1.0, 0.25]}
    pose: {xyz: [0, -0.2, 0.125]}
  - name: seat                           # behind the robot, seat top at 0.65
    box: {size: [1.0, 0.3, 0.4]}
    pose: {xyz: [0, -0.55, 0.45]}
  - name: seat_back
    box: {size: [1.0, 0.1, 0.7]}
    pose: {xyz: [0, -0.65, 1.0]}
  - name: roof                           # underside at 2.05 (HRP-2 head top ~1.8 on the cabin floor)
    box: {size: [1.4, 1.2, 0.05]}
    pose: {xyz: [0, -0.2, 2.075]}
  - name: pillar_front                   # door frame: opening x in [-0.45, 0.45] at y = 0.3
    box: {size: [0.1, 0.1, 1.8]}
    pose: {xyz: [0.5, 0.3, 1.15]}
  - name: pillar_rear
    box: {size: [0.1, 0.1, 1.8]}
    pose: {xyz: [-0.5, 0.3, 1.15]}
  - name: grab_bar                       # the frame to hold: a bar along the front pillar
    cylinder: {radius: 0.02, length: 0.8}
    pose: {xyz: [0.42, 0.25, 1.1]}
    friction: 0.8
  - name: side_panel_front               # cabin side below the door frame, x in [0.45, 0.6]
    box: {size: [0.15, 0.1, 0.5]}
    pose: {xyz: [0.525, 0.3, 0.5]}
  - name: running_board                  # y in [0.3, 0.65], top at 0.12: half of the drop
    box: {size: [0.9, 0.35, 0.12]}
    pose: {xyz: [0, 0.475, 0.06]}
