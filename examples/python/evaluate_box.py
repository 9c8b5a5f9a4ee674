"""The paper's box grasp through Python: four contacts on the sides of the 2 x 2 x 5 box,
its weight 0.1 of the grip force. Run from the repository root:

    PYTHONPATH=build/python /usr/bin/python3 examples/python/evaluate_box.py
"""

import pathlib

import numpy as np

import grasp

DATA = pathlib.Path(__file__).resolve().parents[2] / "data"

mesh = grasp.Mesh.load(DATA / "box_2x2x5.obj")
positions = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0]], dtype=float)
normals = -positions  # pointing into the box
result = grasp.evaluate(mesh, positions, normals, gravity=(0, 0, -0.1))

print(f"status {result.status}, force closure {result.force_closure}, "
      f"{result.num_hyperplanes} hyperplanes")
print(f"min radius {result.min_radius_exact:.4f} (exact), {result.min_radius:.4f} on "
      f"{result.num_directions} directions, towards {np.round(result.worst_direction, 3)}")
print(f"volume {result.volume:.4f} ({result.volume_method}), epsilon {result.epsilon:.4f}")
# the heaviest weight it holds lies between 0.29 and 0.31 (README, "Where we differ")
for weight in (0.29, 0.31):
    held = grasp.evaluate(mesh, positions, normals, gravity=(0, 0, -weight),
                          directions="grid:30").offset_resistible
    print(f"weight {weight}: {'held' if held else 'not held'}")
