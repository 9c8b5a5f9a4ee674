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


# ACRONYM's Panda finger markers (acronym_tools' create_gripper_marker), in its hand frame H:
# the fingers at x_H = +-0.041 from z_H 0.066 to 0.11217, the TCP at z_H 0.1034
MARKER_LEFT = np.array([[4.1e-02, 0, 6.6e-02], [4.1e-02, 0, 1.1217e-01]])
MARKER_RIGHT = np.array([[-4.1e-02, 0, 6.6e-02], [-4.1e-02, 0, 1.1217e-01]])


def test_acronym_export(database, tmp_path):
    h5py = pytest.importorskip("h5py")
    out = tmp_path / "acronym"
    run_cli("db", "export", "--db", database, "--format", "acronym", "--out", out)
    db = grasp.Database(database)
    # X_GH: x_H = y_G (closing), y_H = -x_G, z_H = z_G, the TCP 0.1034 m ahead of H
    X_GH = np.array([[0, -1, 0, 0], [1, 0, 0, 0], [0, 0, 1, -0.1034], [0, 0, 0, 1]], float)
    panda = grasp.Gripper.load("panda")
    for name in ("can", "bracket"):
        columns = db.grasps(object=name)
        n = len(columns["rank"])
        with h5py.File(out / f"{name}.h5", "r") as f:
            transforms = f["grasps/transforms"][()]
            assert transforms.shape == (n, 4, 4) and transforms.dtype == np.float64
            np.testing.assert_array_equal(f["grasps/tcp_transforms"][()], columns["pose"])
            np.testing.assert_allclose(transforms, columns["pose"] @ X_GH, rtol=0, atol=1e-15)
            np.testing.assert_array_equal(f["grasps/widths"][()], columns["width"])
            for key in ("min_radius_exact", "min_radius", "volume", "epsilon", "gws_volume"):
                np.testing.assert_array_equal(f[f"grasps/qualities/disturbance/{key}"][()],
                                              columns[key])
            assert "flex" not in f["grasps/qualities"]
            assert f["object/file"][()].decode().endswith(f"{name}.obj")
            assert f["object/scale"][()] == 1.0
            assert f["gripper/type"][()].decode() == "panda"
            assert f["gripper/tcp_offset"][()] == pytest.approx(0.1034)
            counts = f["grasps/num_contacts"][()]
            positions = f["grasps/contacts/positions"][()]
            assert positions.shape[:2] == (n, counts.max())
            results = db.results(object=name)[0]["grasps"]
            for i in range(n):
                # the stored contacts, read back
                expected = np.array([c["position"] for c in results[i]["grasp"]["contacts"]])
                np.testing.assert_array_equal(positions[i, :counts[i]], expected)
                assert np.isnan(positions[i, counts[i]:]).all()
                # ACRONYM's finger markers drawn through the transform land on our pads: in G
                # they pass the pad centres (x_G = 0, z_G = 0 between the marker's ends) on the
                # sides of the contacts, outside them (the marker shows the open hand)
                X_GO = np.linalg.inv(columns["pose"][i])
                for marker, side in ((MARKER_LEFT, 1), (MARKER_RIGHT, -1)):
                    ends = (X_GO @ transforms[i] @ np.c_[marker, np.ones(2)].T)[:3].T
                    np.testing.assert_allclose(ends[:, 0], 0, atol=1e-12)
                    np.testing.assert_allclose(ends[:, 1], side * 0.041, atol=1e-12)
                    assert ends[0, 2] < -0.02 and ends[1, 2] > 0.008
                    contacts_G = (X_GO @ np.c_[expected, np.ones(len(expected))].T)[:3].T
                    pad = contacts_G[np.sign(contacts_G[:, 1]) == side]
                    assert len(pad) > 0
                    assert (np.abs(pad[:, 1]) <= 0.041).all()
                    assert (np.abs(pad[:, 0]) <= 0.009 + 1e-9).all()
                    assert (np.abs(pad[:, 2]) <= 0.0087 + 1e-9).all()


def test_ply_export(database, tmp_path):
    out = tmp_path / "scenes"
    run_cli("db", "export", "--db", database, "--format", "ply", "--out", out)
    db = grasp.Database(database)
    for name in ("can", "bracket"):
        kept = len(db.grasps(object=name)["rank"])
        lines = (out / f"{name}.ply").read_text().splitlines()
        assert f"and {kept} grippers at their grasps" in lines[2]


def test_validations(database, tmp_path):
    # a copy, validated for the can's best grasp: the columns, the query and the export agree
    path = tmp_path / "validated.sqlite"
    shutil.copy(database, path)
    run_cli("validate", "--db", path, "--object", "can", "--top", "1", "--shake-cycles", "1",
            "--push-rate", "20", "--quiet", "--out", tmp_path / "v.json")
    report = json.loads((tmp_path / "v.json").read_text())["validations"][0]
    db = grasp.Database(path)
    can = db.grasps(object="can")
    assert can["object_in_gripper"].dtype == np.int8
    assert list(can["object_in_gripper"]) == [int(report["hold_success"])] + [-1] * (
        len(can["rank"]) - 1)
    expected = np.inf if report["breaking_force"] is None else report["breaking_force"]
    assert can["breaking_force"][0] == expected
    assert np.isnan(can["breaking_force"][1:]).all()
    stored = db.results(object="can")[0]["grasps"][0]["validation"]
    assert stored["hold_success"] == report["hold_success"]
    assert stored["setup"]["gripper"] == "panda"
    assert db.results(object="bracket")[0]["grasps"][0]["validation"] is None
    h5py = pytest.importorskip("h5py")
    out = tmp_path / "acronym"
    run_cli("db", "export", "--db", path, "--format", "acronym", "--out", out)
    with h5py.File(out / "can.h5", "r") as f:
        np.testing.assert_array_equal(f["grasps/qualities/mujoco/object_in_gripper"][()],
                                      can["object_in_gripper"])
        np.testing.assert_array_equal(f["grasps/qualities/mujoco/breaking_force"][()],
                                      can["breaking_force"])
    with h5py.File(out / "bracket.h5", "r") as f:
        assert "mujoco" not in f["grasps/qualities"]
