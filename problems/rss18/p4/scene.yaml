# p4: hit a ball with a stick
# Scene of problem 4 of the RSS 2018 puzzles (shared/puzzles/rss18.md). Units: m, rad, kg.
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
  - name: blueBall
    shape: ssBox
    size: [0.1, 0.1, 0.1, 0.05]
    pos: [0.5, 0.5, 0.77]
    mass: 0.1
    colour: [0.1, 0.2, 0.9]
    roles: [object]
  - name: stick
    shape: ssBox
    size: [0.8, 0.07, 0.07, 0.03]
    pos: [0.3, -0.5, 0.755]
    # rss18.md gives z = 0.75, 5 mm into the table; 0.755 rests it on the top.
    mass: 0.2
    colour: [0.6, 0.4, 0.2]
    roles: [object]
  - name: bucket
    parent: table
    poseIn: world
    # The green target area: a thin plate sunk into the table, its top flush with the table
    # top (rss18.md: z 0.7005, 0.5 mm above it; a ball sliding on the table cannot step onto
    # a plate that is higher, and every slide-then-sit path carried that 0.5 mm as violation).
    shape: ssBox
    size: [0.3, 0.3, 0.04, 0.01]
    pos: [1.3, -0.8, 0.70]
    colour: [0.1, 0.7, 0.2]
    roles: [support]
