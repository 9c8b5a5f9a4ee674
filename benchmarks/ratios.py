#!/usr/bin/env python3
"""Prints the speed ratios of one grasp_benchmarks run (its --benchmark_out JSON file).

Usage: python3 benchmarks/ratios.py bench.json
Every ratio divides two timings of the same run, so machine load affects both alike.
"""
import json
import sys


def main(path):
    with open(path) as f:
        run = json.load(f)
    t = {b["name"]: b["real_time"] * {"ns": 1e-6, "us": 1e-3, "ms": 1.0}[b["time_unit"]]
         for b in run["benchmarks"] if b.get("run_type", "iteration") == "iteration"
         and "error_occurred" not in b}
    ctx = run["context"]
    print(f"# {ctx.get('host_name', '?')}, {ctx['num_cpus']} x {ctx['mhz_per_cpu']} MHz, "
          f"{ctx['date']}, load {ctx.get('load_avg', '?')}")
    print("\n| case | naive ms | paper best N | paper ms | fast ms | naive/paper | naive/fast |")
    print("|---|---|---|---|---|---|---|")
    for load in (0, 10, 20):
        naive = t.get(f"BM_BoxSurfaceNaive/{load}")
        papers = {int(k.split("/")[2]): v for k, v in t.items()
                  if k.startswith(f"BM_BoxSurfacePaper/{load}/")}
        fast = t.get(f"BM_BoxSurfaceFast/{load}")
        if naive is None or not papers or fast is None:
            continue
        n, paper = min(papers.items(), key=lambda kv: kv[1])
        print(f"| box, gravity {load / 100:.1f} | {naive:.3f} | {n} | {paper:.3f} | {fast:.3f} "
              f"| {naive / paper:.1f} | {naive / fast:.1f} |")
    for cones, label in ((0, "every vertex (mu_d inf)"), (1, "cones (mu_d 1.5)")):
        names = [f"BM_YcbSurface{a}/{cones}/iterations:{i}" for a, i in
                 (("Naive", 2), ("Paper", 3))] + [f"BM_YcbSurfaceFast/{cones}"]
        if all(n in t for n in names):
            naive, paper, fast = (t[n] for n in names)
            print(f"| YCB mustard, {label} | {naive:.1f} | 16 | {paper:.1f} | {fast:.2f} "
                  f"| {naive / paper:.1f} | {naive / fast:.0f} |")
    print("\n| case | exact min ms | naive grid ms | naive/exact |")
    print("|---|---|---|---|")
    for load in (0, 10, 20):
        exact, naive = t.get(f"BM_BoxExactMinRadius/{load}"), t.get(f"BM_BoxSurfaceNaive/{load}")
        if exact and naive:
            print(f"| box, gravity {load / 100:.1f} | {exact:.4f} | {naive:.3f} | {naive / exact:.0f} |")
    for cones in (0, 1):
        exact = t.get(f"BM_YcbExactMinRadius/{cones}")
        naive = t.get(f"BM_YcbSurfaceNaive/{cones}/iterations:2")
        if exact and naive:
            print(f"| YCB mustard, {'cones' if cones else 'every vertex'} | {exact:.3f} "
                  f"| {naive:.1f} | {naive / exact:.0f} |")
    print("\n| full evaluation | ms |")
    print("|---|---|")
    for key, label in (("BM_BoxFullEvaluate/0", "box (hull, exact min, grid:10 S, quadrature volume)"),
                       ("BM_YcbFullEvaluate/0/0", "YCB, every vertex: hull, exact min, grid:10 S"),
                       ("BM_YcbFullEvaluate/0/1", "YCB, every vertex: the same plus exact volume"),
                       ("BM_YcbFullEvaluate/1/0", "YCB, cones: hull, exact min, grid:10 S"),
                       ("BM_YcbFullEvaluate/1/1", "YCB, cones: the same plus quadrature volume")):
        if key in t:
            print(f"| {label} | {t[key]:.2f} |")


if __name__ == "__main__":
    main(sys.argv[1])
