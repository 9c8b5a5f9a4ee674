#!/usr/bin/env python3
"""Planning cost per candidate against mesh size: `grasp plan` on procedural spheres (geodesic
domes of 20 * 4^level triangles, radius 35 mm, every vertex on the hull) with the Panda, one
thread, no pruning, so that every candidate is scored. Prints a Markdown table of the CPU
milliseconds per scored candidate in each stage (stats.cpu_seconds / stats.scored) and the
ratio of the whole to the smallest sphere's.

    python3 benchmarks/mesh_size.py build/grasp [--levels 5 6 7 8] [--samples 100]
"""

import argparse
import json
import math
import subprocess
import sys
import tempfile
from pathlib import Path


def dome(level):
    """Vertices and triangles of an icosahedron subdivided `level` times, on the unit sphere."""
    t = (1 + 5 ** 0.5) / 2
    vertices = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t),
                (0, -1, -t), (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    vertices = [tuple(c / math.sqrt(sum(x * x for x in v)) for c in v) for v in vertices]
    faces = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4),
             (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8),
             (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    for _ in range(level):
        middle = {}

        def at(a, b):
            key = (min(a, b), max(a, b))
            if key not in middle:
                m = [x + y for x, y in zip(vertices[a], vertices[b])]
                n = math.sqrt(sum(x * x for x in m))
                vertices.append(tuple(x / n for x in m))
                middle[key] = len(vertices) - 1
            return middle[key]

        faces = [f for a, b, c in faces
                 for ab, bc, ca in [(at(a, b), at(b, c), at(c, a))]
                 for f in ((a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca))]
    return vertices, faces


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("grasp")
    parser.add_argument("--levels", type=int, nargs="+", default=[5, 6, 7, 8])
    parser.add_argument("--samples", type=int, default=100)
    args = parser.parse_args()
    rows, first = [], None
    with tempfile.TemporaryDirectory() as tmp:
        for level in args.levels:
            vertices, faces = dome(level)
            mesh = Path(tmp) / f"sphere{level}.obj"
            with open(mesh, "w") as f:
                f.writelines("v %.9f %.9f %.9f\n" % tuple(0.035 * c for c in v) for v in vertices)
                f.writelines("f %d %d %d\n" % (a + 1, b + 1, c + 1) for a, b, c in faces)
            out = Path(tmp) / f"plan{level}.json"
            subprocess.run([args.grasp, "plan", "--mesh", str(mesh), "--gripper", "panda",
                            "--samples", str(args.samples), "--top", "5", "--threads", "1",
                            "--no-prune", "--quiet", "--out", str(out)], check=True)
            stats = json.loads(out.read_text())["stats"]
            cpu = {k: 1000 * v / stats["scored"] for k, v in stats["cpu_seconds"].items()}
            total = sum(cpu.values())
            first = first or total
            rows.append((len(faces), len(vertices), stats["scored"], cpu, total, total / first))
    print("| triangles | vertices | scored | sampling | collision | hull | scores | "
          "all (ms per candidate) | ratio |")
    print("|---|---|---|---|---|---|---|---|---|")
    for faces, vertices, scored, cpu, total, ratio in rows:
        print(f"| {faces:,} | {vertices:,} | {scored} | {cpu['sampling']:.2f} | "
              f"{cpu['collision']:.2f} | {cpu['hull']:.2f} | {cpu['scores']:.2f} | "
              f"{total:.2f} | {ratio:.2f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
