"""Plans Panda grasps of a YCB object, evaluates the best one's disturbance-force surface S and
plots S's cross-sections with the planes x = 0, y = 0 and z = 0 into a PNG. Run from the
repository root (needs ../shared/meshes/ycb and python3-matplotlib):

    PYTHONPATH=build/python /usr/bin/python3 examples/python/plan_ycb_sections.py [OUT.png]
"""

import pathlib
import sys

import numpy as np

import grasp

ROOT = pathlib.Path(__file__).resolve().parents[2]
MESH = ROOT.parent / "shared" / "meshes" / "ycb" / "005_tomato_soup_can" / "textured.obj"


def section(surface, axis):
    """The directions in the plane normal to `axis` (by angle) and S's points there, 2-D."""
    others = [k for k in range(3) if k != axis]
    inside = np.abs(surface.directions[:, axis]) < 1e-9
    u = surface.directions[inside][:, others]
    r = surface.radius[inside]
    order = np.argsort(np.arctan2(u[:, 1], u[:, 0]))
    points = u[order] * r[order, None]
    return np.vstack([points, points[:1]]), others


def main():
    if not MESH.exists():
        print(f"skipped: {MESH} is absent")
        return 0
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "ycb_sections.png")
    mesh = grasp.Mesh.load(MESH)
    planned = grasp.plan(mesh, "panda", samples=200, top=5, seed=1)
    if not planned.grasps:
        print("no grasp found")
        return 1
    best = planned[0]
    print(f"{len(planned)} grasps; best min_radius {best.score:.4f}, width {best.width:.4f} m")
    # the surface of the best grasp, its weight 0.1 of the grip force
    result = grasp.evaluate_many(mesh, [best], gravity=(0, 0, -0.1), directions="grid:5")[0]
    figure, axes = plt.subplots(1, 3, figsize=(12, 4))
    names = "xyz"
    for axis, ax in enumerate(axes):
        points, others = section(result.surface, axis)
        finite = np.all(np.isfinite(points), axis=1)
        ax.plot(points[finite, 0], points[finite, 1], "-", color="tab:blue")
        ax.plot(0, 0, "k+")
        ax.set_aspect("equal")
        ax.set_xlabel(f"force {names[others[0]]}")
        ax.set_ylabel(f"force {names[others[1]]}")
        ax.set_title(f"S in the plane {names[axis]} = 0")
    figure.suptitle(f"{MESH.parent.name}: best Panda grasp, weight 0.1 (min radius "
                    f"{result.min_radius_exact:.3f})")
    figure.tight_layout()
    figure.savefig(out, dpi=100)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
