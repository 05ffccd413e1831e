#!/usr/bin/env python3
"""Writes finger.obj and finger.rig.json: the hand-made one-finger test rig.

A closed tube (a capsule of radius 1 along +y, y from -1 to 9), two joints (`mcp` at y=2 with
flex and abduct, `pip` at y=5 with flex), a closed wrinkle of constraint points at each joint,
standard points spawned from triangles and a few constraint points over each moved segment
(influenced), and an inflation point on the
flexor side (-z) of the distal segment with a weight curve. Run it again after changing it; the
tests read the files it writes.
"""
import json
import math
import os

RADIUS = 1.0
LENGTH = 8.0
SEGMENTS = 16
CAP_RINGS = 4
STEP = 0.5

def capsule():
    rings = []  # (y, radius) of every circle, bottom to top
    for k in range(1, CAP_RINGS):
        a = -math.pi / 2 + k * (math.pi / 2) / CAP_RINGS
        rings.append((RADIUS * math.sin(a), RADIUS * math.cos(a)))
    n = int(round(LENGTH / STEP))
    for k in range(n + 1):
        rings.append((k * STEP, RADIUS))
    for k in range(1, CAP_RINGS):
        a = k * (math.pi / 2) / CAP_RINGS
        rings.append((LENGTH + RADIUS * math.sin(a), RADIUS * math.cos(a)))
    verts = [(0.0, -RADIUS, 0.0)]
    for y, r in rings:
        for s in range(SEGMENTS):
            t = 2 * math.pi * s / SEGMENTS
            verts.append((r * math.cos(t), y, r * math.sin(t)))
    verts.append((0.0, LENGTH + RADIUS, 0.0))
    top = len(verts) - 1
    ring = lambda i, s: 1 + i * SEGMENTS + s % SEGMENTS
    tris = []
    for s in range(SEGMENTS):  # counter-clockwise seen from outside
        tris.append((0, ring(0, s), ring(0, s + 1)))
    for i in range(len(rings) - 1):
        for s in range(SEGMENTS):
            a, b, c, d = ring(i, s), ring(i, s + 1), ring(i + 1, s + 1), ring(i + 1, s)
            tris.append((a, d, c))
            tris.append((a, c, b))
    last = len(rings) - 1
    for s in range(SEGMENTS):
        tris.append((top, ring(last, s + 1), ring(last, s)))
    return verts, tris, rings

def main():
    here = os.path.dirname(os.path.abspath(__file__))
    verts, tris, rings = capsule()
    with open(os.path.join(here, "finger.obj"), "w") as f:
        f.write("# one-finger test mesh: a capsule of radius 1 along +y (make_finger_rig.py)\n")
        for v in verts:
            f.write("v %r %r %r\n" % v)
        for t in tris:
            f.write("f %d %d %d\n" % (t[0] + 1, t[1] + 1, t[2] + 1))

    points = []
    def add(kind, position, **extra):
        p = {"id": 100 + len(points), "kind": kind, "position": [round(c, 12) if kind != "constraint" else c for c in position], "weight": 1}
        p.update(extra)
        points.append(p)
        return p["id"]

    def ring_index(y):
        return next(i for i, (ry, r) in enumerate(rings) if abs(ry - y) < 1e-9 and r == RADIUS)

    def line_at(y):
        i = ring_index(y)
        ids = []
        for s in range(0, SEGMENTS, 2):  # 8 constraint points around the ring
            v = 1 + i * SEGMENTS + s
            ids.append(add("constraint", verts[v], vertex=v))
        return ids  # ids[0] at +x, ids[4] at -x

    def constraints_at(y, steps):
        i = ring_index(y)
        ids = []
        for s in steps:
            v = 1 + i * SEGMENTS + s
            ids.append(add("constraint", verts[v], vertex=v))
        return ids

    def spawned_between(y0, y1, offset=0.3):
        ids = []
        for t, (a, b, c) in enumerate(tris):
            centre = [(verts[a][k] + verts[b][k] + verts[c][k]) / 3 for k in range(3)]
            if not (y0 < centre[1] < y1):
                continue
            if t % 6 != 0:
                continue
            e1 = [verts[b][k] - verts[a][k] for k in range(3)]
            e2 = [verts[c][k] - verts[a][k] for k in range(3)]
            nrm = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]]
            ln = math.sqrt(sum(x * x for x in nrm))
            ids.append(add("standard", [centre[k] + offset * nrm[k] / ln for k in range(3)], triangle=t, offset=offset))
        return ids

    base = spawned_between(-1.5, 1.0)            # in no wrinkle: the base stays
    mcp_line = line_at(2.0)
    mcp_influenced = spawned_between(2.6, 4.5) + constraints_at(3.5, [3, 11])
    pip_line = line_at(5.0)
    pip_influenced = spawned_between(5.6, 9.5) + constraints_at(7.0, [1, 5, 9, 13])
    inflation = add("inflation", [0.0, 6.5, -1.6])

    rig = {
        "format": "handrig-rig",
        "version": "1.0",
        "mesh": {"path": "finger.obj"},
        "dffd": {"degree": 3, "cage": {"kind": "box", "scale": 1.5}},
        "control_points": points,
        "skeleton": {"joints": [
            {"name": "mcp", "parent": None, "center": [0, 2, 0],
             "dofs": [{"name": "flex", "axis": [-1, 0, 0], "min": -20, "max": 90},
                      {"name": "abduct", "axis": [0, 0, 1], "min": -20, "max": 20}]},
            {"name": "pip", "parent": "mcp", "center": [0, 5, 0],
             "dofs": [{"name": "flex", "axis": [-1, 0, 0], "min": 0, "max": 110}]},
        ]},
        "wrinkles": [
            {"name": "mcp", "joint": "mcp", "wrinkle_points": mcp_line, "closed": True,
             "axis_points": [mcp_line[0], mcp_line[4]], "influenced_points": mcp_influenced},
            {"name": "pip", "joint": "pip", "dof": "flex", "wrinkle_points": pip_line, "closed": True,
             "axis_points": [pip_line[0], pip_line[4]], "influenced_points": pip_influenced,
             "inflation_point": inflation, "inflation_curve": [[0, 1], [90, 4]]},
        ],
    }
    del base
    with open(os.path.join(here, "finger.rig.json"), "w") as f:
        json.dump(rig, f, indent=1)
        f.write("\n")

main()
