# push-to-pad: corvid's own puzzle. A box stands within reach on the table; a flat target pad
# lies beyond reach. A stick can push the box along a straight line until it rests on the
# pad. Designed for a push that ends with the pushed object coming to rest on another support
# (push followed by sit; none of the RSS'18 puzzles needs that). Units: m, rad, kg.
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
  - name: box
    shape: ssBox
    size: [0.1, 0.1, 0.1, 0.02]
    pos: [0.75, 0.1, 0.77]
    mass: 0.2
    colour: [0.8, 0.5, 0.1]
    roles: [object]
  - name: stick
    shape: ssBox
    size: [0.8, 0.025, 0.04, 0.01]
    pos: [0.4, -0.5, 0.74]
    mass: 0.2
    colour: [0.6, 0.4, 0.2]
    roles: [object, pusher]
  - name: pad
    parent: table
    poseIn: world
    shape: ssBox
    # Like the RSS'18 bucket: a plate sunk into the table, its top flush with the table's.
    size: [0.3, 0.3, 0.04, 0.01]
    pos: [1.45, 0.1, 0.70]
    colour: [0.1, 0.7, 0.2]
    roles: [support]
