"""grasp.Database reads what `grasp db build` wrote, as `grasp db query` shows it."""

import json
import shutil

import numpy as np
import pytest

import grasp
from conftest import DATA, run_cli


@pytest.fixture(scope="module")
def database(tmp_path_factory):
    root = tmp_path_factory.mktemp("db")
    meshes = root / "objects"
    meshes.mkdir()
    shutil.copy(DATA / "can.obj", meshes / "can.obj")
    shutil.copy(DATA / "bracket.obj", meshes / "bracket.obj")
    path = root / "grasps.sqlite"
    run_cli("db", "build", "--meshes", meshes, "--db", path, "--gripper", "panda", "--samples",
            "30", "--top", "3", "--seed", "4", "--quiet")
    return path


def test_runs_and_objects(database):
    db = grasp.Database(database)
    runs = db.runs()
    assert len(runs) == 1
    assert runs[0]["objects_done"] == 2 and runs[0]["gripper"]["name"] == "panda"
    assert runs[0]["seed"] == 4
    names = sorted(o["name"] for o in db.objects())
    assert names == ["bracket", "can"]


def test_grasps_match_query(database):
    db = grasp.Database(database)
    columns = db.grasps()
    query = json.loads(run_cli("db", "query", "--db", database).stdout)
    expected = [(doc["object"]["name"], g) for doc in query for g in doc["grasps"]]
    n = len(expected)
    assert n > 0
    assert columns["position"].shape == (n, 3) and columns["position"].dtype == np.float64
    assert columns["quaternion_wxyz"].shape == (n, 4)
    assert columns["pose"].shape == (n, 4, 4)
    assert columns["rank"].dtype == np.int64 and columns["force_closure"].dtype == bool
    for i, (name, g) in enumerate(expected):
        assert columns["object"][i] == name
        assert columns["rank"][i] == g["rank"]
        assert columns["score"][i] == g["score"]
        np.testing.assert_array_equal(columns["pose"][i], g["pose"]["matrix"])
        np.testing.assert_array_equal(columns["position"][i], g["pose"]["position"])
        assert columns["min_radius_exact"][i] == g["metrics"]["min_radius_exact"]
        assert columns["width"][i] == g["width"]
    # filters
    can = db.grasps(object="can", top=1)
    assert list(can["object"]) == ["can"] and list(can["rank"]) == [0]
