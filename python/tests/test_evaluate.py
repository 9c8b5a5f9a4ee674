"""grasp.evaluate and grasp.evaluate_many against `grasp eval` on the same inputs."""

import json
import math

import numpy as np
import pytest

import grasp
from conftest import DATA, cli_json

# the fields of a `grasp eval` document that are not the result itself
DOCUMENT_BLOCKS = ("grasp_version", "mesh", "params")


def result_fields(doc):
    return {k: v for k, v in doc.items() if k not in DOCUMENT_BLOCKS}


def test_paper_box_matches_cli(box_path, box_contacts):
    positions, normals = box_contacts
    mesh = grasp.Mesh.load(box_path)
    result = grasp.evaluate(mesh, positions, normals, gravity=(0, 0, -0.1))
    doc = cli_json("eval", "--mesh", box_path, "--contacts", DATA / "box_4contacts.json",
                   "--gravity", "0,0,-0.1")
    # every field and every number identical
    fields = result.as_dict()
    params = fields.pop("params")
    assert fields == result_fields(doc)
    for key, value in params.items():
        assert doc["params"][key] == value, key
    # the paper's box: force closure, 416 merged hyperplanes, 614 directions
    assert result.status == "ok"
    assert result.force_closure and result.offset_resistible
    assert result.num_hyperplanes == 416
    assert result.min_radius_exact == doc["min_radius_exact"] > 0
    assert result.epsilon == doc["epsilon"]
    assert result.volume_method == doc["volume_method"]
    np.testing.assert_array_equal(result.surface.radius, doc["surface"]["radius"])
    np.testing.assert_array_equal(result.surface.directions, doc["surface"]["directions"])


def test_paper_box_limit_load(box_path, box_contacts):
    # README, "Where we differ from the paper": 0.29 is resistible, 0.31 is not
    mesh = grasp.Mesh.load(box_path)
    held = grasp.evaluate(mesh, *box_contacts, gravity=(0, 0, -0.29), directions="grid:30")
    dropped = grasp.evaluate(mesh, *box_contacts, gravity=(0, 0, -0.31), directions="grid:30")
    assert held.offset_resistible and held.status == "ok"
    assert not dropped.offset_resistible and dropped.status == "offset_not_resistible"
    np.testing.assert_array_equal(dropped.surface.radius, np.zeros(dropped.num_directions))


def test_shapes_and_dtypes(box_path, box_contacts):
    result = grasp.evaluate(grasp.Mesh.load(box_path), *box_contacts)
    assert result.surface.directions.shape == (614, 3)
    assert result.surface.radius.shape == (614,)
    assert result.surface.directions.dtype == np.float64
    assert result.surface.radius.dtype == np.float64
    assert result.surface.points().shape == (614, 3)
    assert result.centroid.shape == (3,) and result.centroid.dtype == np.float64
    assert result.worst_direction.shape == (3,)
    assert isinstance(result.worst_vertex, int)
    assert isinstance(result.force_closure, bool)
    assert result.num_contacts == 4 and result.num_directions == 614
    np.testing.assert_allclose(np.linalg.norm(result.surface.directions, axis=1), 1.0)


def test_options_match_cli(box_path, box_contacts, tmp_path):
    positions, normals = box_contacts
    tangents = np.array([[0, 0, 1], [0, 1, 0], [0, 0, 1], [1, 0, 0]], dtype=float)
    contacts = {"contacts": [{"position": p.tolist(), "normal": n.tolist(), "tangent": t.tolist()}
                             for p, n, t in zip(positions, normals, tangents)]}
    path = tmp_path / "contacts.json"
    path.write_text(json.dumps(contacts))
    options = dict(mu=0.5, edges=6, mu_disturbance=math.inf, gravity=(0.01, 0, -0.05),
                   offset_wrench=(0, 0.02, 0, 0.001, 0, 0), directions="geodesic:2",
                   task_region="box:-1,-1,-2.5,1,1,0", algorithm="paper")
    result = grasp.evaluate(grasp.Mesh.load(box_path), positions, normals, tangents, **options)
    doc = cli_json("eval", "--mesh", box_path, "--contacts", path, "--mu", "0.5", "--edges", "6",
                   "--mu-disturbance", "inf", "--gravity", "0.01,0,-0.05", "--offset-wrench",
                   "0,0.02,0,0.001,0,0", "--directions", "geodesic:2", "--task-region",
                   "box:-1,-1,-2.5,1,1,0", "--algorithm", "paper")
    fields = result.as_dict()
    params = fields.pop("params")
    assert fields == result_fields(doc)
    assert params["mu_disturbance"] == "inf" and params["algorithm"] == "paper"
    assert result.num_directions == 162
    assert result.min_radius == doc["min_radius"]


def test_evaluate_many_matches_cli(box_path):
    doc_in = json.loads((DATA / "box_grasps.json").read_text())
    grasps = [{"positions": [c["position"] for c in g["contacts"]],
               "normals": [c["normal"] for c in g["contacts"]]} for g in doc_in["grasps"]]
    mesh = grasp.Mesh.load(box_path)
    results = grasp.evaluate_many(mesh, grasps, gravity=(0, 0, -0.1), directions="grid:15",
                                  threads=2)
    doc = cli_json("eval", "--mesh", box_path, "--contacts", DATA / "box_grasps.json",
                   "--gravity", "0,0,-0.1", "--directions", "grid:15")
    assert len(results) == doc["num_grasps"] == len(grasps)
    for result, expected in zip(results, doc["results"]):
        fields = result.as_dict()
        fields.pop("params")
        expected = dict(expected)
        expected.pop("name", None)
        assert fields == expected
    # the same with one thread, and grasp by grasp
    again = grasp.evaluate_many(mesh, grasps, gravity=(0, 0, -0.1), directions="grid:15",
                                threads=1)
    assert [r.as_dict() for r in again] == [r.as_dict() for r in results]


def test_planned_grasps_evaluate_as_planned():
    mesh = grasp.Mesh.load(DATA / "can.obj")
    planned = grasp.plan(mesh, "panda", samples=40, top=3, seed=1, threads=1)
    assert len(planned) > 0
    results = grasp.evaluate_many(mesh, planned.grasps)
    for g, r in zip(planned, results):
        assert r.min_radius_exact == g.metrics.min_radius_exact
        assert r.epsilon == g.metrics.epsilon
