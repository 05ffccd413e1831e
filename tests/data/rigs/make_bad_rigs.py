#!/usr/bin/env python3
"""Writes bad/*: one broken rig per class of bad input in DESIGN.md §4, each finger.rig.json with
one change. tests/unit/rig/test_rig_errors.cpp lists what each must report."""
import copy
import json
import os

here = os.path.dirname(os.path.abspath(__file__))
good = json.load(open(os.path.join(here, "finger.rig.json")))
good["mesh"]["path"] = "../finger.obj"
out = os.path.join(here, "bad")
os.makedirs(out, exist_ok=True)

def write(name, rig=None, text=None):
    with open(os.path.join(out, name + ".rig.json"), "w") as f:
        f.write(text if text is not None else json.dumps(rig, indent=1) + "\n")

def bad(name, change):
    rig = copy.deepcopy(good)
    change(rig)
    write(name, rig)

def points(rig): return rig["control_points"]
def joints(rig): return rig["skeleton"]["joints"]
def wrinkle(rig, k): return rig["wrinkles"][k]
def constraint(rig): return next(p for p in points(rig) if p["kind"] == "constraint")

text = json.dumps(good, indent=1)
write("syntax", text=text.replace('"closed": true', '"closed": true,,', 1))
write("non-finite", text=text.replace('"weight": 1', '"weight": 1e999', 1))
bad("format", lambda r: r.update(format="handrig-pose"))
bad("major-version", lambda r: r.update(version="2.0"))
bad("wrong-type", lambda r: points(r)[3].update(position="here"))
bad("missing-field", lambda r: points(r)[2].pop("position"))
bad("missing-skeleton", lambda r: r.pop("skeleton"))
bad("duplicate-id", lambda r: points(r)[5].update(id=points(r)[4]["id"]))
bad("duplicate-joint", lambda r: joints(r)[1].update(name="mcp"))
bad("duplicate-wrinkle", lambda r: wrinkle(r, 1).update(name="mcp"))
bad("dangling-point", lambda r: wrinkle(r, 1)["influenced_points"].append(77))
bad("dangling-axis-point", lambda r: wrinkle(r, 1)["axis_points"].__setitem__(1, 77))
bad("dangling-joint", lambda r: wrinkle(r, 0).update(joint="thumb"))
bad("dangling-dof", lambda r: wrinkle(r, 1).update(dof="twist"))
bad("dangling-parent", lambda r: joints(r)[1].update(parent="wrist"))
bad("dangling-axis-from", lambda r: (wrinkle(r, 1).pop("axis_points"), wrinkle(r, 1).update(axis_from="wrist")))
bad("dangling-inflation", lambda r: wrinkle(r, 1).update(inflation_point=77))
bad("joint-cycle", lambda r: joints(r)[0].update(parent="pip"))
bad("axis-from-cycle", lambda r: [(wrinkle(r, k).pop("axis_points"), wrinkle(r, k).update(axis_from=wrinkle(r, 1 - k)["name"])) for k in (0, 1)])
bad("empty-source-name", lambda r: joints(r)[1].update(source_name=""))
bad("duplicate-source-name", lambda r: (joints(r)[0].update(source_name="Bone.001"), joints(r)[1].update(source_name="Bone.001")))
bad("zero-axis", lambda r: joints(r)[1]["dofs"][0].update(axis=[0, 0, 0]))
bad("same-axis-points", lambda r: wrinkle(r, 0)["axis_points"].__setitem__(1, wrinkle(r, 0)["axis_points"][0]))
bad("axis-point-outside", lambda r: wrinkle(r, 0)["axis_points"].__setitem__(1, wrinkle(r, 1)["wrinkle_points"][2]))
bad("no-axis", lambda r: wrinkle(r, 0).pop("axis_points"))
bad("two-axes", lambda r: wrinkle(r, 0).update(axis_from="pip"))
bad("constraint-away", lambda r: constraint(r)["position"].__setitem__(2, constraint(r)["position"][2] + 0.1))
bad("constraint-no-vertex", lambda r: constraint(r).pop("vertex"))
bad("vertex-out-of-range", lambda r: constraint(r).update(vertex=100000))
bad("vertex-bound-twice", lambda r: [p for p in points(r) if p["kind"] == "constraint"][1].update(vertex=constraint(r)["vertex"], position=constraint(r)["position"]))
bad("triangle-out-of-range", lambda r: next(p for p in points(r) if "triangle" in p).update(triangle=5000))
bad("degree", lambda r: r["dffd"].update(degree=2))
bad("negative-weight", lambda r: points(r)[0].update(weight=-1))
bad("min-above-max", lambda r: joints(r)[1]["dofs"][0].update(min=100, max=10))
bad("curve-not-increasing", lambda r: wrinkle(r, 1).update(inflation_curve=[[0, 1], [90, 4], [45, 2]]))
bad("curve-not-positive", lambda r: wrinkle(r, 1).update(inflation_curve=[[0, 1], [90, 0]]))
bad("inflation-not-inflation", lambda r: wrinkle(r, 1).update(inflation_point=wrinkle(r, 1)["influenced_points"][0]))
bad("closed-too-short", lambda r: wrinkle(r, 0).update(wrinkle_points=wrinkle(r, 0)["axis_points"]))
bad("pose-unknown-joint", lambda r: r.update(pose={"dip": {"flex": 10}}))
bad("pose-unknown-dof", lambda r: r.update(pose={"pip": {"abduct": 10}}))
bad("coincident-points", lambda r: points(r)[1].update(position=points(r)[0]["position"]))
bad("mesh-missing", lambda r: r["mesh"].update(path="../nowhere.obj"))
bad("mesh-unreadable", lambda r: r["mesh"].update(path="bad-mesh.obj"))
bad("mesh-non-manifold", lambda r: r["mesh"].update(path="../../meshes/fin_nonmanifold.off"))
with open(os.path.join(out, "bad-mesh.obj"), "w") as f:
    f.write("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n")
