# p2: paper strip
# Scene of problem 2 of the RSS 2018 puzzles (shared/puzzles/rss18.md). Units: m, rad, kg.
# Sizes of sphere-swept boxes are [x, y, z, r]: full outer extents and rounding radius.
# Masses are corvid's choice (the original assumed equal masses): balls 0.1 kg, sticks 0.2 kg,
# stick tips 0.05 kg, the box 0.2 kg, the paper 0.05 kg.
robot:
  urdf: ../../robots/two_arm.urdf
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
  - name: redBall
    shape: ssBox
    size: [0.06, 0.06, 0.06, 0.02]
    pos: [1.1, 0, 0.75]
    mass: 0.1
    colour: [0.9, 0.1, 0.1]
    roles: [object]
  - name: stick
    shape: ssBox
    size: [0.8, 0.025, 0.04, 0.01]
    pos: [0.5, -0.7, 0.74]
    mass: 0.2
    colour: [0.6, 0.4, 0.2]
    roles: [object, pusher]
  - name: paper
    shape: ssBox
    size: [1.0, 0.2, 0.004, 0.002]
    pos: [0.6, 0.7, 0.722]
    # rss18.md gives z = 0.72 (the paper's centre in the table top); 0.722 rests it on the top.
    mass: 0.05
    colour: [0.95, 0.95, 0.95]
    roles: [object, support]
