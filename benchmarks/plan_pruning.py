#!/usr/bin/env python3
"""Whole `grasp plan` runs with and without pruning on the twelve YCB objects (issue 12's
planner benchmark): 2 threads, 4,000 draws, top 20, the Panda, default evaluator parameters.
Each object is planned with and without pruning in turn (alternating which goes first), REPEATS
times; the table gives medians and the ratio of the search times measured in this one run, and
checks that both give the same grasps.

Usage: python3 benchmarks/plan_pruning.py [--grasp build/grasp] [--shared ../shared]
                                          [--repeats 3] [--draws 4000] [--gripper panda]
                                          [--score min_radius]
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile

OBJECTS = ["003_cracker_box", "004_sugar_box", "005_tomato_soup_can", "006_mustard_bottle",
           "009_gelatin_box", "010_potted_meat_can", "011_banana", "021_bleach_cleanser",
           "025_mug", "035_power_drill", "037_scissors", "048_hammer"]


def plan(grasp, mesh, gripper, draws, prune, out, score):
    command = [grasp, "plan", "--mesh", mesh, "--gripper", gripper, "--samples", str(draws),
               "--top", "20", "--threads", "2", "--score", score, "--quiet", "--out", out]
    if not prune:
        command.append("--no-prune")
    subprocess.run(command, check=True)
    with open(out) as f:
        return json.load(f)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--grasp", default="build/grasp")
    parser.add_argument("--shared", default="../shared")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--draws", type=int, default=4000)
    parser.add_argument("--gripper", default="panda")
    parser.add_argument("--score", default="min_radius", help="min_radius, volume or epsilon")
    args = parser.parse_args()
    if not os.path.isdir(os.path.join(args.shared, "meshes", "ycb")):
        sys.exit("plan_pruning: %s/meshes/ycb not found" % args.shared)
    print("| object | free | pruned | search s (pruned / full) | search x | evaluated/s "
          "(pruned / full) | final s | whole run s (pruned / full) | same grasps |")
    print("|---|---|---|---|---|---|---|---|---|")
    ratios = []
    with tempfile.TemporaryDirectory() as tmp:
        for index, name in enumerate(OBJECTS):
            mesh = os.path.join(args.shared, "meshes", "ycb", name, "textured.obj")
            runs = {True: [], False: []}
            for r in range(args.repeats):
                order = [True, False] if (r + index) % 2 == 0 else [False, True]
                for prune in order:
                    runs[prune].append(plan(args.grasp, mesh, args.gripper, args.draws, prune,
                                            os.path.join(tmp, "p.json"), args.score))
            same = all(a["grasps"] == runs[True][0]["grasps"] for a in runs[True] + runs[False])

            def median(prune, key):
                return statistics.median(d["stats"][key] for d in runs[prune])

            search_p, search_f = median(True, "search_seconds"), median(False, "search_seconds")
            free = runs[False][0]["stats"]["collision_free"]
            ratio = search_f / search_p if search_p > 0 else float("nan")
            ratios.append(ratio)
            print("| %s | %d | %d | %.3f / %.3f | %.2f | %s / %s | %.2f | %.2f / %.2f | %s |" % (
                name, free, median(True, "pruned"), search_p, search_f, ratio,
                format(int(free / search_p), ",") if search_p > 0 else "-",
                format(int(free / search_f), ",") if search_f > 0 else "-",
                median(True, "final_seconds"), median(True, "seconds"), median(False, "seconds"),
                "yes" if same else "NO"))
    print()
    print("search speedup (full / pruned): median %.2f, min %.2f, max %.2f" % (
        statistics.median(ratios), min(ratios), max(ratios)))


if __name__ == "__main__":
    main()
