# Grasp-and-place scene for the path-optimisation tests and benchmarks: the two-arm robot of
# problems/robots, a table (as in the RSS'18 puzzles), a box in front of the right arm and a
# tray plate on the table to its left. Units: m, rad, kg.
robot:
  urdf: ../../../problems/robots/two_arm.urdf
  pos: [-0.4, 0, 0]
  q0: {right_s0: 0.08, right_s1: -1.0, right_e0: 1.17, right_e1: 1.94, right_w0: -0.67, right_w1: 1.02, right_w2: 0.5,
       left_s0: -0.08, left_s1: -1.0, left_e0: -1.17, left_e1: 1.94, left_w0: 0.67, left_w1: 1.02, left_w2: -0.5}
  grippers: [gripperR, gripperL]
frames:
  - name: table
    shape: ssBox
    size: [2.0, 3.0, 0.04, 0.02]
    pos: [0.8, 0, 0.7]
    colour: [0.55, 0.45, 0.35]
    roles: [support]
  - name: box
    shape: ssBox
    size: [0.08, 0.08, 0.08, 0.02]
    pos: [0.35, -0.3, 0.76]
    mass: 0.2
    colour: [0.9, 0.6, 0.1]
    roles: [object]
  - name: tray
    parent: table
    poseIn: world
    shape: ssBox
    size: [0.25, 0.25, 0.04, 0.01]
    pos: [0.4, 0.2, 0.7005]
    colour: [0.1, 0.7, 0.2]
    roles: [support]
  - name: farBox
    shape: ssBox
    size: [0.08, 0.08, 0.08, 0.02]
    pos: [1.7, 0.0, 0.76]
    mass: 0.2
    colour: [0.5, 0.5, 0.5]
    roles: [object]
