# relay-throw: corvid's own puzzle. The blue ball lies at the far left edge of the table,
# within reach of the left arm only; the bucket lies far to the right and out of reach of
# both arms. Designed for a handover followed by a throw (none of the RSS'18 puzzles needs
# that combination): grasp with the left gripper, hand the ball to the right one, throw it,
# and let it come to rest in the bucket. Units: m, rad, kg.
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
    pos: [0.35, 0.75, 0.77]
    mass: 0.1
    colour: [0.1, 0.2, 0.9]
    roles: [object]
  - name: bucket
    parent: table
    poseIn: world
    shape: ssBox
    size: [0.3, 0.3, 0.04, 0.01]
    pos: [1.3, -1.1, 0.70]
    colour: [0.1, 0.7, 0.2]
    roles: [support]
