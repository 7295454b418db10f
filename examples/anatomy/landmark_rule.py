#!/usr/bin/env python3
"""Landmarks and placements of examples/anatomy/adult-C3-C7.toml, by a fixed rule.

The shared OpenSim cervical meshes (../shared/data/opensim-models/Geometry/cervN.obj; adult,
metres, each in its own OpenSim body frame: x anterior, y superior, z right) come without
landmarks and are not placed in situ. This script picks landmark vertices by a rule and
stacks the meshes; run it from the repository root to reproduce the numbers in the build file
(python3 examples/anatomy/landmark_rule.py). Standard library only.

Rule, per mesh:
  body  = vertices with x >= x_max - 15 mm and |z| <= 8 mm (the vertebral body, anterior);
  y_mid = middle of the body's y range;
  superior_endplate = mean of the body vertices with y >= y_mid;
  inferior_endplate = mean of the body vertices with y <  y_mid;
  left/right_superior_articular_process = the highest (max y) vertex posterior to the body
          (x < the body's min x) with z < -5 mm (left) / z > +5 mm (right).
Placement (translation only, C7 fixed at its own frame): each child is moved so that its body's
mean x equals its parent's and its body's lowest vertex lies DISC_M above the parent body's
highest vertex. DISC_M = 5 mm is an [assumption] (adult cervical disc height is ~4-6 mm).
"""
import os

GEOMETRY = os.path.join(os.path.dirname(__file__), "..", "..", "..", "shared", "data",
                        "opensim-models", "Geometry")
DISC_M = 0.005
CHAIN = ["cerv7", "cerv6", "cerv5", "cerv4", "cerv3"]  # from the base up


def vertices(name):
    with open(os.path.join(GEOMETRY, name + ".obj")) as f:
        return [[float(x) for x in line.split()[1:4]] for line in f if line.startswith("v ")]


def landmarks(v):
    x_max = max(p[0] for p in v)
    body = [i for i, p in enumerate(v) if p[0] >= x_max - 0.015 and abs(p[2]) <= 0.008]
    y_lo, y_hi = min(v[i][1] for i in body), max(v[i][1] for i in body)
    y_mid = 0.5 * (y_lo + y_hi)
    x_body_min = min(v[i][0] for i in body)
    posterior = [i for i, p in enumerate(v) if p[0] < x_body_min]
    return {
        "superior_endplate": [i for i in body if v[i][1] >= y_mid],
        "inferior_endplate": [i for i in body if v[i][1] < y_mid],
        "left_superior_articular_process": [max((i for i in posterior if v[i][2] < -0.005), key=lambda i: v[i][1])],
        "right_superior_articular_process": [max((i for i in posterior if v[i][2] > 0.005), key=lambda i: v[i][1])],
    }, body


def main():
    place = {CHAIN[0]: [0.0, 0.0, 0.0]}
    info = {}
    for name in CHAIN:
        v = vertices(name)
        marks, body = landmarks(v)
        info[name] = (v, marks, body)
    for parent, child in zip(CHAIN, CHAIN[1:]):
        vp, _, bp = info[parent]
        vc, _, bc = info[child]
        mean_x = lambda v, b: sum(v[i][0] for i in b) / len(b)
        dx = place[parent][0] + mean_x(vp, bp) - mean_x(vc, bc)
        dy = place[parent][1] + max(vp[i][1] for i in bp) + DISC_M - min(vc[i][1] for i in bc)
        place[child] = [dx, dy, 0.0]
    for name in CHAIN:
        print(f"# {name}: placement position_m = [{place[name][0]:.6f}, {place[name][1]:.6f}, 0.0]")
        for k, idx in info[name][1].items():
            print(f"{k} = {{ vertices = {idx} }}")


if __name__ == "__main__":
    main()
