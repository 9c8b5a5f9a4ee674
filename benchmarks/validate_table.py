#!/usr/bin/env python3
"""Fidelity table of `grasp validate` on YCB objects (benchmarks/README.md, "Physics validation").

For each object: plan with the Panda, simulate the top grasps with the object's CoACD pieces as
its collision geometry, and report the median (and quartiles) of measured / predicted breaking
force, the grasps that lost a finger's touch on settling (no_grasp), the median total
normal force after settling over the grip force, the Spearman correlations of min_radius and
epsilon with the breaking force, the hold success rate of the top 5 and the wall time per
grasp; then the means and counts over the objects.

Usage: python3 benchmarks/validate_table.py GRASP_BINARY YCB_DIR [OBJECT ...] [--top N]
                                            [--samples N] [--gripper NAME_OR_YAML]
                                            [--grip-force N]
"""
import glob
import json
import os
import statistics
import subprocess
import sys
import tempfile


def quartiles(values):
    if len(values) < 2:
        return (values[0], values[0], values[0]) if values else (None, None, None)
    q = statistics.quantiles(values, n=4, method="inclusive")
    return q[0], statistics.median(values), q[2]


def fmt(x, digits=2):
    return "-" if x is None else f"{x:.{digits}f}"


def main():
    args = [a for a in sys.argv[1:]]
    options = {"--top": "10", "--samples": "300", "--gripper": "panda", "--grip-force": None}
    for key in list(options):
        if key in args:
            i = args.index(key)
            options[key] = args[i + 1]
            del args[i:i + 2]
    top = int(options["--top"])
    binary, ycb = args[0], args[1]
    objects = args[2:] or sorted(d for d in os.listdir(ycb) if os.path.isdir(os.path.join(ycb, d)))
    print("| object | grasps | no grasp | held (top 5) | ratio median [q1, q3] | slips by rotation | "
          "normal force / grip | spearman min_radius | spearman epsilon | s per grasp |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    grip = ["--grip-force", options["--grip-force"]] if options["--grip-force"] else []
    spearman = []  # (min_radius, epsilon) per object with both
    held_all = [0, 0]
    with tempfile.TemporaryDirectory() as tmp:
        for name in objects:
            mesh = os.path.join(ycb, name, "textured.obj")
            parts = sorted(glob.glob(os.path.join(ycb, name, "textured_coacd_*.stl")))
            plan = os.path.join(tmp, name + "_plan.json")
            out = os.path.join(tmp, name + "_validate.json")
            subprocess.run([binary, "plan", "--mesh", mesh, "--gripper", options["--gripper"],
                            "--samples", options["--samples"], "--top", str(top), "--quiet",
                            "--out", plan], check=True)
            if not json.load(open(plan))["grasps"]:
                print(f"| {name} | 0 (the plan found none) | | | | | | | | |", flush=True)
                continue
            subprocess.run([binary, "validate", "--plan", plan, "--quiet", "--out", out, *grip,
                            "--object-parts", *parts], check=True)
            doc = json.load(open(out))
            v = doc["validations"]
            ratios = [g["force_ratio"] for g in v if g["force_ratio"] is not None]
            q1, med, q3 = quartiles(ratios)
            rotation = sum(1 for g in v if g["breaking_force"] is not None
                           and g["slip_angle"] > 3.0 and g["slip_distance"] <= 0.002)
            held5 = sum(1 for g in v[:5] if g["hold_success"])
            wall = statistics.mean(g["wall_seconds"] for g in v) if v else None
            sp = doc["spearman"]
            no_grasp = sum(1 for g in v if g["status"] == "no_grasp")
            force = doc["objects"][0]["grip_force"]
            normal = [g["settle_normal_force"] / force for g in v if g["status"] != "no_grasp"]
            normal_med = statistics.median(normal) if normal else None
            held_all[0] += held5
            held_all[1] += min(5, len(v))
            if sp["min_radius"] is not None and sp["epsilon"] is not None:
                spearman.append((sp["min_radius"], sp["epsilon"]))
            print(f"| {name} | {len(v)} | {no_grasp} | {held5}/{min(5, len(v))} | "
                  f"{fmt(med)} [{fmt(q1)}, {fmt(q3)}] | {rotation}/{len(ratios)} | "
                  f"{fmt(normal_med)} | {fmt(sp['min_radius'])} | {fmt(sp['epsilon'])} | "
                  f"{fmt(wall, 1)} |", flush=True)
    if spearman:
        better = sum(1 for a, b in spearman if a > b)
        worse = sum(1 for a, b in spearman if a < b)
        print(f"\nSpearman over {len(spearman)} objects: min_radius mean "
              f"{statistics.mean(a for a, _ in spearman):.2f}, epsilon mean "
              f"{statistics.mean(b for _, b in spearman):.2f}; min_radius better on {better}, "
              f"worse on {worse}. Held (top 5): {held_all[0]}/{held_all[1]}.")


if __name__ == "__main__":
    main()
