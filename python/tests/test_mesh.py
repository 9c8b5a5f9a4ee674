"""grasp.Mesh: files, numpy arrays and trimesh-like objects, cleaned as the CLI cleans."""

import warnings

import numpy as np
import pytest

import grasp
from conftest import DATA, run_cli


def test_load_shapes_and_info(box_path):
    mesh = grasp.Mesh.load(box_path)
    assert mesh.vertices.shape == (8, 3) and mesh.vertices.dtype == np.float64
    assert mesh.faces.shape == (12, 3) and mesh.faces.dtype == np.int64
    assert mesh.info["closed"] is True
    assert mesh.info["volume"] == pytest.approx(20.0)
    assert mesh.path == str(box_path)
    np.testing.assert_allclose(mesh.centroid, 0, atol=1e-12)


def test_arrays_equal_file(box_path, box_contacts):
    loaded = grasp.Mesh.load(box_path)
    arrays = grasp.Mesh(loaded.vertices, loaded.faces)
    np.testing.assert_array_equal(arrays.vertices, loaded.vertices)
    np.testing.assert_array_equal(arrays.faces, loaded.faces)
    a = grasp.evaluate(loaded, *box_contacts).as_dict()
    b = grasp.evaluate(arrays, *box_contacts).as_dict()
    assert a == b


def test_duck_typed_trimesh(box_path, box_contacts):
    loaded = grasp.Mesh.load(box_path)

    class FakeTrimesh:  # what trimesh.Trimesh offers: vertices and faces as arrays
        vertices = loaded.vertices.astype(np.float32).astype(np.float64)
        faces = loaded.faces.astype(np.int32)

    mesh = grasp.Mesh(FakeTrimesh())
    assert mesh.faces.shape == (12, 3)
    assert (grasp.evaluate(mesh, *box_contacts).min_radius_exact ==
            grasp.evaluate(loaded, *box_contacts).min_radius_exact)


def test_cleaning_merges_and_drops(box_path):
    loaded = grasp.Mesh.load(box_path)
    # one triangle soup: every corner its own vertex, plus a degenerate face
    soup = loaded.vertices[loaded.faces.ravel()]
    faces = np.arange(len(soup)).reshape(-1, 3)
    faces = np.vstack([faces, [[0, 0, 1]]])
    mesh = grasp.Mesh(soup, faces)
    assert mesh.vertices.shape == (8, 3)
    assert mesh.info["merged_vertices"] == 36 - 8
    assert mesh.info["dropped_degenerate"] == 1
    assert mesh.info["input_faces"] == 13


def test_open_mesh_warns_as_cli(box_path, tmp_path):
    loaded = grasp.Mesh.load(box_path)
    # the box without its last triangle, as a file and as arrays
    path = tmp_path / "open.obj"
    lines = [f"v {x!r} {y!r} {z!r}" for x, y, z in loaded.vertices]
    lines += [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in loaded.faces[:-1]]
    path.write_text("\n".join(lines) + "\n")
    with pytest.warns(grasp.GraspWarning) as caught:
        grasp.Mesh.load(path)
    cli = run_cli("eval", "--mesh", path, "--contacts", DATA / "box_4contacts.json",
                  "--directions", "grid:30")
    cli_warnings = [line.split(": warning: ", 1)[1] for line in cli.stderr.splitlines()
                    if ": warning: " in line]
    messages = [str(w.message) for w in caught]
    assert messages and all(m in cli_warnings for m in messages)
    with pytest.warns(grasp.GraspWarning, match="open"):
        grasp.Mesh(loaded.vertices, loaded.faces[:-1], name="open box")


def test_closed_mesh_does_not_warn(box_path):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        grasp.Mesh.load(box_path)
