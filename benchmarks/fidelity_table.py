#!/usr/bin/env python3
"""Fidelity of the scores over stratified candidates (benchmarks/README.md, "Fidelity over
stratified candidates"; issue 21, item 6).

Per object and configuration: `grasp plan --samples N --top 200`, then about C force-closure
grasps spread evenly over the plan's score range (the score's quantiles: evenly spaced ranks,
the best and the worst included) plus the plan's top 5, written as a plan document with only
those grasps (their original ranks kept), and `grasp validate` on it with the published masses
and the object's CoACD pieces. Measures, per object and pooled over the objects:

- for each score (min_radius_exact, volume, epsilon; robust.min_radius and robust.epsilon when
  the plan's grasps carry a `robust` object): the Spearman correlation (average ranks for ties)
  with the breaking force, and the AUC of the score predicting hold_success (Mann-Whitney, ties
  count one half), over the stratified picks whose simulation status is `ok`. A grasp that did
  not slip up to the largest push is censored: it enters at that push, max_push x grip_force, a
  lower bound of its breaking force;
- the median [quartiles] of measured / predicted breaking force over the same grasps (censored
  ones at their lower bound, max push / predicted);
- top-5 hold: how many of the plan's 5 best-ranked grasps held (a non-ok status counts as not
  held), and their median measured / predicted.

Configurations: each contact model of --contact-model (comma list) with the weight on
(--weight: `grasp plan --mass KG` from the masses file) or off, or both (--weight both). Every
configuration prints one markdown table, then one summary table has a row per configuration.
--configs lists the configurations instead, e.g. patch:on,patch:off,corners:on.
The plans and validations are kept under --work DIR; a rerun with the same DIR reuses the
validations already there (so a table can be re-printed, or an interrupted run resumed).

Usage: python3 benchmarks/fidelity_table.py GRASP_BINARY YCB_DIR [--objects A,B,...]
           [--gripper NAME_OR_YAML] [--samples N] [--candidates C] [--contact-model patch,corners]
           [--weight [on|off|both]] [--masses FILE.csv] [--threads N] [--work DIR]
           [--configs MODEL:on|off,...] [--robust N] [--tabulate-only]
       python3 benchmarks/fidelity_table.py --self-test

--robust N plans with `--robust-samples N` (the robust scores' columns; the runs are kept apart
from those without). --tabulate-only runs nothing: it tabulates the validations already under --work DIR and lists
the other objects as not run. --self-test checks the statistics (Spearman, AUC, the
stratified picks) against independent references.
"""
import glob
import json
import os
import statistics
import subprocess
import sys
import time

sys.dont_write_bytecode = True  # importing validate_table leaves no __pycache__ in benchmarks/
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from validate_table import fmt, quartiles  # noqa: E402

TOP_PLAN = 200  # grasps kept by the plan: the population the candidates are drawn from
TOP_HOLD = 5    # the plan's best-ranked grasps whose hold is reported
MIN_GRASPS = 10  # objects with fewer stratified grasps than this are left out of the second mean

# (column name, how to read the score from a plan grasp)
SCORES = [
    ("min_radius", lambda g: g["metrics"].get("min_radius_exact")),
    ("volume", lambda g: g["metrics"].get("volume")),
    ("epsilon", lambda g: g["metrics"].get("epsilon")),
    ("robust min_radius", lambda g: (g.get("robust") or {}).get("min_radius")),
    ("robust epsilon", lambda g: (g.get("robust") or {}).get("epsilon")),
]


def fail(message):
    print(f"fidelity_table.py: {message}", file=sys.stderr)
    sys.exit(2)


def run(command):
    """Runs a grasp command; its failure is one line and exit code 2 (its own message went to
    standard error already)."""
    result = subprocess.run(command)
    if result.returncode != 0:
        fail(f"'{' '.join(command[:2])}' failed with exit code {result.returncode}")


def progress(message):
    print(f"[{time.strftime('%H:%M:%S')}] {message}", file=sys.stderr, flush=True)


def ranks(values):
    """1-based ranks, ties given the average of their ranks."""
    order = sorted(range(len(values)), key=lambda i: values[i])
    out = [0.0] * len(values)
    i = 0
    while i < len(order):
        j = i
        while j + 1 < len(order) and values[order[j + 1]] == values[order[i]]:
            j += 1
        for k in range(i, j + 1):
            out[order[k]] = (i + j) / 2 + 1
        i = j + 1
    return out


def spearman(x, y):
    """Spearman's rho (Pearson of average ranks); None for fewer than 3 pairs or a constant
    column."""
    if len(x) < 3:
        return None
    rx, ry = ranks(x), ranks(y)
    mx, my = statistics.mean(rx), statistics.mean(ry)
    sxy = sum((a - mx) * (b - my) for a, b in zip(rx, ry))
    sxx = sum((a - mx) ** 2 for a in rx)
    syy = sum((b - my) ** 2 for b in ry)
    if sxx == 0 or syy == 0:
        return None
    return sxy / (sxx * syy) ** 0.5


def auc(scores, labels):
    """Probability that a held grasp scores above one that did not (ties one half); None
    without both classes."""
    pos = [s for s, held in zip(scores, labels) if held]
    neg = [s for s, held in zip(scores, labels) if not held]
    if not pos or not neg:
        return None
    wins = sum(1.0 if p > n else 0.5 if p == n else 0.0 for p in pos for n in neg)
    return wins / (len(pos) * len(neg))


def stratified(grasps, count):
    """About count force-closure grasps spread evenly over the ranks (score quantiles), best
    and worst included; all of them when there are no more than count."""
    closure = sorted((g for g in grasps if g["metrics"].get("force_closure")),
                     key=lambda g: g["rank"])
    if len(closure) <= count:
        return closure
    if count == 1:
        return closure[:1]
    picks = sorted({round(i * (len(closure) - 1) / (count - 1)) for i in range(count)})
    return [closure[i] for i in picks]


def self_test():
    """Checks the statistics against independent references; exit code 1 on a mismatch."""
    problems = []
    # Without ties: 1 - 6 sum d^2 / (n (n^2 - 1)); x against y of ranks 2 1 4 3 5: d^2 sums to 4.
    rho = spearman([1, 2, 3, 4, 5], [20, 10, 40, 30, 50])
    if abs(rho - (1 - 6 * 4 / (5 * 24))) > 1e-12:
        problems.append(f"spearman without ties {rho}")
    # With ties (y's 7 twice, average ranks 3.5): Pearson of the ranks, worked by hand:
    # rx 1..5, ry 1 2 3.5 5 3.5; sxy 8, sxx 10, syy 9.5.
    rho = spearman([1, 2, 3, 4, 5], [5, 6, 7, 8, 7])
    if abs(rho - 8 / (10 * 9.5) ** 0.5) > 1e-12:
        problems.append(f"spearman with ties {rho}")
    if spearman([1, 2, 3], [4, 4, 4]) is not None or spearman([1, 2], [1, 2]) is not None:
        problems.append("spearman of a constant column or two pairs is not None")
    # AUC against the Mann-Whitney U from the rank sum of the held grasps.
    scores = [0.3, 0.1, 0.4, 0.4, 0.2, 0.9, 0.5, 0.1]
    held = [True, False, True, False, False, True, True, True]
    r = ranks(scores)
    n_pos, n_neg = sum(held), len(held) - sum(held)
    u = sum(x for x, h in zip(r, held) if h) - n_pos * (n_pos + 1) / 2
    if abs(auc(scores, held) - u / (n_pos * n_neg)) > 1e-12:
        problems.append(f"auc {auc(scores, held)} against {u / (n_pos * n_neg)}")
    if auc([1, 2], [True, True]) is not None:
        problems.append("auc of one class is not None")
    # Stratified picks: evenly spaced ranks over the force-closure grasps, ends included.
    grasps = [{"rank": k, "metrics": {"force_closure": k % 10 != 3}} for k in range(200)]
    picks = [g["rank"] for g in stratified(grasps, 40)]
    closure = [k for k in range(200) if k % 10 != 3]
    position = [closure.index(k) if k in closure else None for k in picks]
    gaps = {b - a for a, b in zip(position, position[1:]) if a is not None and b is not None}
    if len(picks) != 40 or picks[0] != 0 or picks[-1] != 199 or not gaps <= {4, 5} \
            or None in position:
        problems.append(f"stratified picks {picks}")
    if [g["rank"] for g in stratified(grasps[:5], 40)] != [0, 1, 2, 4]:
        problems.append("stratified with fewer grasps than asked does not keep them all")
    for p in problems:
        print(f"self-test failed: {p}", file=sys.stderr)
    print("self-test " + ("failed" if problems else "passed"), file=sys.stderr)
    sys.exit(1 if problems else 0)


def parse(argv):
    options = {"--objects": None, "--gripper": "panda", "--samples": "2000",
               "--candidates": "40", "--contact-model": "patch", "--weight": "off",
               "--masses": None, "--threads": "2", "--work": None, "--tabulate-only": False,
               "--configs": None, "--robust": "0"}
    args = list(argv)
    positional = []
    i = 0
    while i < len(args):
        a = args[i]
        if a in ("-h", "--help"):
            print(__doc__)
            sys.exit(0)
        if a == "--self-test":
            self_test()
        if a == "--tabulate-only":
            options[a] = True
            i += 1
        elif a == "--weight" and (i + 1 == len(args) or args[i + 1] not in ("on", "off", "both")):
            options["--weight"] = "on"
            i += 1
        elif a in options:
            if i + 1 == len(args):
                fail(f"{a} needs a value")
            options[a] = args[i + 1]
            i += 2
        elif a.startswith("--"):
            fail(f"unknown option {a}")
        else:
            positional.append(a)
            i += 1
    if len(positional) != 2:
        fail("expected GRASP_BINARY YCB_DIR (see --help)")
    if options["--weight"] not in ("on", "off", "both"):
        fail(f"--weight must be on, off or both, not {options['--weight']}")
    models = options["--contact-model"].split(",")
    for m in models:
        if m not in ("patch", "corners"):
            fail(f"--contact-model must be patch or corners, not {m}")
    for key in ("--samples", "--candidates", "--threads", "--robust"):
        if not options[key].isdigit() or int(options[key]) < (
                0 if key in ("--threads", "--robust") else 1):
            fail(f"{key} must be a positive integer, not {options[key]}")
    weights = {"on": [True], "off": [False], "both": [True, False]}[options["--weight"]]
    configs = [(m, w) for m in models for w in weights]
    if options["--configs"]:
        configs = []
        for item in options["--configs"].split(","):
            model, _, weight = item.partition(":")
            if model not in ("patch", "corners") or weight not in ("on", "off"):
                fail(f"--configs takes MODEL:on|off items (MODEL patch or corners), not {item}")
            configs.append((model, weight == "on"))
    return positional, options, configs


def read_masses(path):
    masses = {}
    with open(path) as f:
        for line in f:
            line = line.strip()
            if not line or line.startswith("#") or line == "name,kg":
                continue
            name, kg = line.split(",")
            masses[name.strip()] = float(kg)
    return masses


def run_object(binary, ycb, name, config, options, masses, work):
    """Plans and validates one object in one configuration; returns the rows for the table
    (None when the plan kept no force-closure grasp)."""
    model, weight = config
    tag = f"{name}_{model}_{'w' if weight else 'nw'}"
    if options["--robust"] != "0":
        tag += "_r" + options["--robust"]
    mesh = os.path.join(ycb, name, "textured.obj")
    parts = sorted(glob.glob(os.path.join(ycb, name, "textured_coacd_*.stl")))
    if not os.path.isfile(mesh):
        fail(f"no mesh {mesh}")
    if not parts:
        fail(f"no CoACD pieces {os.path.join(ycb, name, 'textured_coacd_*.stl')}")
    plan_path = os.path.join(work, tag + "_plan.json")
    subset_path = os.path.join(work, tag + "_subset.json")
    out_path = os.path.join(work, tag + "_validate.json")
    if not os.path.isfile(out_path) and options["--tabulate-only"]:
        progress(f"{tag}: not run (no {out_path})")
        return "not run"
    if not os.path.isfile(out_path):
        command = [binary, "plan", "--mesh", mesh, "--gripper", options["--gripper"],
                   "--samples", options["--samples"], "--top", str(TOP_PLAN),
                   "--contact-model", model, "--threads", options["--threads"], "--quiet",
                   "--out", plan_path]
        if weight:
            command += ["--mass", str(masses[name])]
        if options["--robust"] != "0":
            command += ["--robust-samples", options["--robust"]]
        start = time.time()
        run(command)
        plan = json.load(open(plan_path))
        picks = stratified(plan["grasps"], int(options["--candidates"]))
        if not picks:
            progress(f"{tag}: the plan kept no force-closure grasp")
            return None
        chosen = {g["rank"] for g in picks} | {g["rank"] for g in plan["grasps"][:TOP_HOLD]}
        subset = dict(plan)
        subset["grasps"] = [g for g in plan["grasps"] if g["rank"] in chosen]
        with open(subset_path, "w") as f:
            json.dump(subset, f)
        progress(f"{tag}: plan kept {len(plan['grasps'])} in {time.time() - start:.1f} s; "
                 f"validating {len(subset['grasps'])}")
        start = time.time()
        run([binary, "validate", "--plan", subset_path, "--masses",
                        options["--masses"], "--threads", options["--threads"], "--top", "0",
                        "--quiet", "--out", out_path[:-len(".json")] + ".tmp.json", "--object-parts", *parts])
        os.replace(out_path[:-len(".json")] + ".tmp.json", out_path)
        progress(f"{tag}: validated in {time.time() - start:.1f} s")
    else:
        progress(f"{tag}: reusing {out_path}")
    plan = json.load(open(plan_path))
    subset = json.load(open(subset_path))
    doc = json.load(open(out_path))
    obj = doc["objects"][0]
    max_push = obj["params"]["max_push"] * obj["grip_force"]
    by_rank = {g["rank"]: g for g in subset["grasps"]}
    strat = {g["rank"] for g in stratified(plan["grasps"], int(options["--candidates"]))}
    rows = []
    for v in doc["validations"]:
        g = by_rank[v["rank"]]
        censored = v["status"] == "ok" and v["breaking_force"] is None
        force = max_push if censored else v["breaking_force"]
        ratio = (force / v["predicted_force"]
                 if force is not None and v["predicted_force"] else None)
        rows.append({"rank": v["rank"], "status": v["status"], "held": v["hold_success"],
                     "force": force, "censored": censored, "ratio": ratio,
                     "stratified": v["rank"] in strat, "top": v["rank"] < TOP_HOLD,
                     "scores": {s: read(g) for s, read in SCORES},
                     "wall": v["wall_seconds"]})
    return {"kept": len(plan["grasps"]), "rows": rows}


def measures(rows, present):
    """Spearman and AUC per score, the ratio's quartiles, over the stratified ok rows."""
    use = [r for r in rows if r["stratified"] and r["status"] == "ok" and r["force"] is not None]
    out = {"n": len(use), "censored": sum(1 for r in use if r["censored"]),
           "held": sum(1 for r in use if r["held"]),
           "ratio": quartiles([r["ratio"] for r in use if r["ratio"] is not None])}
    for s in present:
        have = [r for r in use if r["scores"][s] is not None]
        x = [r["scores"][s] for r in have]
        out[s] = (spearman(x, [r["force"] for r in have]), auc(x, [r["held"] for r in have]))
    return out


def top_ratio_median(tops):
    """Median measured / predicted over the plan's best-ranked grasps (censored at their
    lower bound)."""
    ratios = [r["ratio"] for r in tops if r["status"] == "ok" and r["ratio"] is not None]
    return statistics.median(ratios) if ratios else None


def table(name, results, present):
    """Prints one configuration's table; returns its summary."""
    head = ["object", "plan kept", "stratified ok", "censored", "held", "top-5 held",
            "top-5 ratio median", "ratio median [q1, q3]"]
    for s in present:
        head += [f"spearman {s}", f"AUC {s}"]
    print(f"\n**{name}**\n")
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    pooled, per_object, top = [], [], [0, 0]
    for obj, res in results:
        if res is None or res == "not run":
            what = "0 (no force-closure grasp)" if res is None else "not run"
            print(f"| {obj} | {what} |" + " |" * (len(head) - 2))
            continue
        rows = res["rows"]
        m = measures(rows, present)
        tops = [r for r in rows if r["top"]]
        held5 = sum(1 for r in tops if r["held"])
        top_ratio = top_ratio_median(tops)
        top[0] += held5
        top[1] += len(tops)
        pooled += rows
        per_object.append(m)
        q1, med, q3 = m["ratio"]
        cells = [obj, str(res["kept"]), str(m["n"]), str(m["censored"]), f"{m['held']}/{m['n']}",
                 f"{held5}/{len(tops)}", fmt(top_ratio), f"{fmt(med)} [{fmt(q1)}, {fmt(q3)}]"]
        for s in present:
            cells += [fmt(m[s][0]), fmt(m[s][1])]
        print("| " + " | ".join(cells) + " |")
    if not per_object:
        return None
    m = measures(pooled, present)
    q1, med, q3 = m["ratio"]
    cells = ["pooled", "", str(m["n"]), str(m["censored"]), f"{m['held']}/{m['n']}",
             f"{top[0]}/{top[1]}", fmt(top_ratio_median([r for r in pooled if r["top"]])),
             f"{fmt(med)} [{fmt(q1)}, {fmt(q3)}]"]
    for s in present:
        cells += [fmt(m[s][0]), fmt(m[s][1])]
    print("| " + " | ".join(cells) + " |")

    def mean_of(objects):
        out = {}
        for s in present:
            sp = [o[s][0] for o in objects if o[s][0] is not None]
            au = [o[s][1] for o in objects if o[s][1] is not None]
            out[s] = (statistics.mean(sp) if sp else None, statistics.mean(au) if au else None)
        return out
    means = mean_of(per_object)
    large = [o for o in per_object if o["n"] >= MIN_GRASPS]
    means_large = mean_of(large)
    for label, values in (("mean over objects", means),
                          (f"mean over the {len(large)} objects with >= {MIN_GRASPS} grasps",
                           means_large)):
        cells = [label, "", "", "", "", "", "", ""]
        for s in present:
            cells += [fmt(values[s][0]), fmt(values[s][1])]
        print("| " + " | ".join(cells) + " |")
    meds = [o["ratio"][1] for o in per_object if o["ratio"][1] is not None]
    in_band = sum(1 for r in meds if 0.8 <= r <= 1.25)
    both = [o for o in per_object
            if o["min_radius"][0] is not None and o["epsilon"][0] is not None]
    ahead = sum(1 for o in both if o["min_radius"][0] > o["epsilon"][0])
    wall = [r["wall"] for r in pooled]
    print(f"\nObjects with a ratio median in [0.8, 1.25]: {in_band}/{len(meds)}; min_radius's "
          f"Spearman above epsilon's on {ahead}/{len(both)} objects; "
          f"mean wall_seconds per grasp {statistics.mean(wall):.1f} s (--threads grasps at once).")
    return {"objects": len(per_object), "means": means, "means_large": means_large,
            "large": len(large), "pooled": m, "top": top,
            "top_ratio": top_ratio_median([r for r in pooled if r["top"]]),
            "in_band": (in_band, len(meds)), "ahead": (ahead, len(both))}


def main():
    (binary, ycb), options, configs = parse(sys.argv[1:])
    here = os.path.dirname(os.path.abspath(__file__))
    options["--masses"] = options["--masses"] or os.path.join(here, "..", "data",
                                                             "ycb_masses.csv")
    if not os.path.isfile(options["--masses"]):
        fail(f"no masses file {options['--masses']}")
    if not os.path.isdir(ycb):
        fail(f"no YCB folder {ycb}")
    masses = read_masses(options["--masses"])
    if options["--objects"]:
        objects = options["--objects"].split(",")
    else:
        objects = sorted(d for d in os.listdir(ycb) if os.path.isdir(os.path.join(ycb, d)))
    for name in objects:
        if name not in masses:
            fail(f"object {name} is not in the masses file {options['--masses']}")
    work = options["--work"] or os.path.join(os.getcwd(), "fidelity_work")
    os.makedirs(work, exist_ok=True)
    gripper = os.path.splitext(os.path.basename(options["--gripper"]))[0]
    summaries = []
    for config in configs:
        results = [(name, run_object(binary, ycb, name, config, options, masses, work))
                   for name in objects]
        present = [s for s, _ in SCORES
                   if any(r["scores"][s] is not None
                          for _, res in results if isinstance(res, dict)
                          for r in res["rows"])]
        label = (f"{gripper}, contact model {config[0]}, weight {'on' if config[1] else 'off'}"
                 f", {options['--samples']} draws, {options['--candidates']} candidates"
                 + (f", robust {options['--robust']} samples" if options["--robust"] != "0"
                    else ""))
        summaries.append((label, table(label, results, present), present))
    print("\n**Summary** (mean over objects of the per-object Spearman / AUC; ratios: pooled "
          "medians; the band counts objects by their stratified median)\n")
    present = [s for s, _ in SCORES if any(s in p for _, _, p in summaries)]
    head = ["configuration", "objects"]
    for s in present:
        head += [f"spearman {s}", f"AUC {s}"]
    head += [f"spearman min_radius / epsilon, objects with >= {MIN_GRASPS}"]
    head += ["ratio median", "top-5 ratio median", "objects ratio in [0.8, 1.25]", "min_radius ahead of epsilon",
             "top-5 held"]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for label, s, p in summaries:
        if s is None:
            print(f"| {label} | 0 |" + " |" * (len(head) - 2))
            continue
        cells = [label, str(s["objects"])]
        for name in present:
            mean = s["means"].get(name, (None, None))
            cells += [fmt(mean[0]), fmt(mean[1])]
        large = s["means_large"]
        cells += [f"{fmt(large['min_radius'][0])} / {fmt(large['epsilon'][0])} "
                  f"({s['large']} objects)"]
        top = s["top"]
        cells += [fmt(s["pooled"]["ratio"][1]), fmt(s["top_ratio"]),
                  f"{s['in_band'][0]}/{s['in_band'][1]}",
                  f"{s['ahead'][0]}/{s['ahead'][1]}",
                  f"{top[0]}/{top[1]} ({100 * top[0] / top[1]:.0f} %)"]
        print("| " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
