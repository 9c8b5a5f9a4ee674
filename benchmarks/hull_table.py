#!/usr/bin/env python3
"""Prints the wrench-hull tables of one grasp_benchmarks run (its --benchmark_out JSON file).

Usage: python3 benchmarks/hull_table.py hull.json
Times are CPU times per hull (each benchmark iteration hulls every wrench set of its
collection; single-threaded, so CPU time leaves out the time a shared host runs others), the
median of the repetitions when there are several; every ratio divides two timings of the same
run.
"""
import json
import sys

SETS = {0: "paper's box (1 grasp)", 1: "Panda pads, mustard bottle (200)",
        2: "random, mustard bottle (200)", 3: "random, box faces (200)"}


def main(path):
    with open(path) as f:
        run = json.load(f)
    # medians when the run has repetitions, else the single iteration rows
    rows = [b for b in run["benchmarks"] if "error_occurred" not in b]
    medians = [b for b in rows if b.get("aggregate_name") == "median"]
    if medians:
        rows = medians
    else:
        rows = [b for b in rows if b.get("run_type", "iteration") == "iteration"]
    per_hull, counters = {}, {}
    for b in rows:
        name = b.get("run_name", b["name"])
        scale = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[b["time_unit"]]
        hulls = b.get("hulls", 1.0)
        per_hull[name] = b["cpu_time"] * scale / hulls
        counters[name] = b
    ctx = run["context"]
    print(f"# {ctx.get('host_name', '?')}, {ctx['num_cpus']} x {ctx['mhz_per_cpu']} MHz, "
          f"{ctx['date']}, load {ctx.get('load_avg', '?')}")
    print("\nCPU ms per hull; the structured walk (ComputeWrenchHull, kAuto) and Qhull's raw "
          "runs (qh_new_qhull only, unmerged for Q0):\n")
    print("| wrench sets | planes | walk | Q0 | default | GraspIt | Q0/walk | default/walk "
          "| GraspIt/walk |")
    print("|---|---|---|---|---|---|---|---|---|")
    for s, label in SETS.items():
        walk = per_hull.get(f"BM_HullWrapper/{s}/2/0")
        q0, qd, qg = (per_hull.get(f"BM_HullQhull/{s}/{o}") for o in range(3))
        if None in (walk, q0, qd, qg):
            continue
        planes = counters[f"BM_HullWrapper/{s}/2/0"]["planes_per_hull"]
        print(f"| {label} | {planes:.0f} | {walk:.3f} | {q0:.3f} | {qd:.3f} | {qg:.3f} "
              f"| {q0 / walk:.2f} | {qd / walk:.2f} | {qg / walk:.2f} |")
    print("\nCPU ms per hull; ComputeWrenchHull (merged planes, dual graph) by method, without "
          "and with the 6-D volume:\n")
    print("| wrench sets | kQhull | kAuto | kQhull/kAuto | kQhull + volume | kAuto + volume "
          "| ratio | walked |")
    print("|---|---|---|---|---|---|---|---|")
    for s, label in SETS.items():
        names = [f"BM_HullWrapper/{s}/{m}/{v}" for v in (0, 1) for m in (0, 2)]
        if any(n not in per_hull for n in names):
            continue
        q, a, qv, av = (per_hull[n] for n in names)
        walked = counters[names[1]]["structured"]
        hulls = counters[names[1]]["hulls"]
        print(f"| {label} | {q:.3f} | {a:.3f} | {q / a:.2f} | {qv:.3f} | {av:.3f} "
              f"| {qv / av:.2f} | {walked:.0f}/{hulls:.0f} |")
    print("\nThe walk alone (ComputeStructuredHull on scaled wrenches), CPU ms per hull:\n")
    print("| wrench sets | ms | ms with volume | ridges | pivots | dependent facets |")
    print("|---|---|---|---|---|---|")
    for s, label in SETS.items():
        w0, w1 = per_hull.get(f"BM_HullWalk/{s}/0"), per_hull.get(f"BM_HullWalk/{s}/1")
        if w0 is None or w1 is None:
            continue
        c = counters[f"BM_HullWalk/{s}/0"]
        print(f"| {label} | {w0:.3f} | {w1:.3f} | {c['ridges_per_hull']:.0f} "
              f"| {c['pivots_per_hull']:.0f} | {c['dependent_per_hull']:.2f} |")


if __name__ == "__main__":
    main(sys.argv[1])
