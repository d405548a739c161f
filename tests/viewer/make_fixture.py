#!/usr/bin/python3
"""Writes ball_throw.trajectory.json: a hand-made corvid-trajectory/1 document in the layout
corvid writes (each skeleton switch at the end of its action's motion): a gripper moves down
to a ball resting on the table (slices 0-4, grasp at 4), carries it (to the release at 10),
and the ball flies under gravity, integrated exactly (x(t) = x0 + vx t, z(t) = z0 + vz t -
g t^2 / 2), until it lands in a bucket at the last slice (sit at 23). Its shapes cover all
the viewer draws: ssBox, capsule, sphere, cylinder and mesh. Used by the viewer tests; run
again to regenerate."""
import json
import math
import os
import sys

dt, g, slices, grasp, release = 0.05, 9.81, 24, 4, 10
identity = [1.0, 0.0, 0.0, 0.0]


def pose(x, y, z, q=identity):
    return [round(x, 6), round(y, 6), round(z, 6)] + q


gripper, ball, modes = [], [], []
x0, z0, vx, vz = -0.6, 0.9, 1.1, 3.0
start = (x0 - 0.3, z0 - 0.2)  # the ball on the table, where the gripper takes it
for k in range(slices):
    if k <= grasp:
        s = k / grasp
        gripper.append(pose(start[0], 0.0, start[1] + 0.09 + 0.3 * (1 - s)))
        ball.append(pose(start[0], 0.0, start[1]))
        modes.append("stable:table" if k < grasp else "stable:gripper")
    elif k <= release:
        s = (k - grasp) / (release - grasp)
        gx, gz = start[0] + (x0 - start[0]) * s, start[1] + (z0 - start[1]) * s
        gripper.append(pose(gx, 0.0, gz + 0.09))
        ball.append(pose(gx, 0.0, gz))
        modes.append("stable:gripper")
    else:
        t = (k - release) * dt
        gripper.append(pose(x0, 0.0, z0 + 0.09))
        ball.append(pose(x0 + vx * t, 0.0, z0 + vz * t - 0.5 * g * t * t))
        modes.append("free" if k < slices - 1 else "stable:bucket")
half = math.sqrt(0.5)
frames = [
    {"name": "table", "shape": "ssBox", "size": [2.0, 1.2, 0.1], "radius": 0.02, "mass": 0.0,
     "color": [0.55, 0.42, 0.3], "role": "fixed", "poses": [pose(0.0, 0.0, 0.6)] * slices},
    {"name": "gripper", "shape": "capsule", "size": [0.06, 0.06, 0.14], "radius": 0.03,
     "mass": 0.0, "color": [0.3, 0.3, 0.35], "role": "gripper", "poses": gripper},
    {"name": "ball", "shape": "sphere", "size": [0.1, 0.1, 0.1], "radius": 0.05, "mass": 0.1,
     "color": [0.85, 0.1, 0.1], "role": "object", "poses": ball, "modes": modes},
    {"name": "bucket", "shape": "cylinder", "size": [0.24, 0.24, 0.2], "radius": 0.0,
     "mass": 0.0, "color": [0.1, 0.35, 0.8, 0.6], "role": "fixed",
     "poses": [pose(ball[-1][0], 0.0, 0.75)] * slices},
    {"name": "wall", "shape": "mesh", "size": [0.1, 0.6, 0.4], "radius": 0.0, "mass": 0.0,
     "color": [0.2, 0.6, 0.3], "role": "fixed",
     "vertices": [[-0.05, -0.3, 0], [0.05, -0.3, 0], [-0.05, 0.3, 0], [0.05, 0.3, 0],
                  [-0.05, -0.3, 0.4], [0.05, -0.3, 0.4], [-0.05, 0.3, 0.4], [0.05, 0.3, 0.4]],
     "poses": [pose(0.9, 0.0, 0.65, [half, 0.0, 0.0, half])] * slices},
]
doc = {
    "format": "corvid-trajectory/1", "dt": dt, "gravity": [0.0, 0.0, -g], "slices": slices,
    "skeleton": [
        {"action": "grasp", "args": ["gripper", "ball"], "slice": grasp, "effects": []},
        {"action": "throw", "args": ["gripper", "ball"], "slice": release, "effects": []},
        {"action": "sit", "args": ["ball", "bucket"], "slice": slices - 1, "effects": []},
    ],
    "frames": frames, "cost": 1.25, "violation": {"eq": 0.0, "ineq": 0.0},
    "goal": [{"literal": "(inside ball bucket)", "predicate": "inside",
              "frames": ["ball", "bucket"], "negated": False}],
}
out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__),
                                                          "ball_throw.trajectory.json")
with open(out, "w") as f:
    json.dump(doc, f, indent=1)
    f.write("\n")
