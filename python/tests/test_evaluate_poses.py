"""grasp.evaluate_poses against `grasp eval --poses` and against the plan the poses came from."""

import json

import numpy as np
import pytest

import grasp
from conftest import DATA, run_cli


@pytest.fixture(scope="module")
def planned():
    return grasp.plan(grasp.Mesh.load(DATA / "can.obj"), "panda", samples=200, top=4, threads=1)


def test_plan_poses_give_the_plans_scores(planned):
    assert len(planned) > 0
    poses = np.array([g.pose for g in planned])
    scored = grasp.evaluate_poses(DATA / "can.obj", "panda", poses, threads=1)
    assert len(scored) == len(planned)
    assert scored.rejected == []
    for a, b in zip(planned, scored):
        assert b.status == "ok"
        assert b.rank == a.rank
        np.testing.assert_allclose(b.contacts.positions, a.contacts.positions, atol=1e-9)
        assert b.metrics.min_radius_exact == pytest.approx(a.metrics.min_radius_exact, rel=1e-9)
    # one pose as a (4, 4) array
    one = grasp.evaluate_poses(DATA / "can.obj", "panda", planned[0].pose)
    assert len(one) == 1 and one[0].score == pytest.approx(planned[0].score, rel=1e-9)


def test_same_document_as_cli(tmp_path, planned):
    poses = [g.pose.tolist() for g in planned]
    file = tmp_path / "poses.json"
    file.write_text(json.dumps({"poses": poses}))
    out = tmp_path / "scored.json"
    run_cli("eval", "--mesh", DATA / "can.obj", "--poses", file, "--threads", "1", "--quiet",
            "--json", out)
    doc = json.loads(out.read_text())
    from_file = grasp.evaluate_poses(DATA / "can.obj", "panda", file)
    from_array = grasp.evaluate_poses(DATA / "can.obj", "panda", np.array(poses))
    assert [g.as_dict() for g in from_file] == doc["grasps"]
    assert [g.as_dict() for g in from_array] == doc["grasps"]
    assert from_file.document["source"] == {"poses": str(file), "format": "json",
                                            "frame": "grasp", "tcp_offset": 0.1034}


def test_missing_poses_are_rejected_with_their_reason(planned):
    away = planned[0].pose.copy()
    away[0, 3] += 1.0
    scored = grasp.evaluate_poses(DATA / "can.obj", "panda", [planned[0].pose, away])
    assert [g.rank for g in scored] == [0]
    assert len(scored.rejected) == 1
    assert scored.rejected[0]["rank"] == 1
    assert scored.rejected[0]["status"] == "too_few_contacts"
    np.testing.assert_array_equal(scored.rejected[0]["pose"], away)


def test_acronym_frame_is_the_hand_frame(planned):
    # X_OH = X_OG X_GH: H 103.4 mm behind G along z_G, x_H = y_G, y_H = -x_G
    X_GH = np.array([[0, -1, 0, 0], [1, 0, 0, 0], [0, 0, 1, -0.1034], [0, 0, 0, 1.0]])
    X_OH = np.array([g.pose @ X_GH for g in planned])
    scored = grasp.evaluate_poses(DATA / "can.obj", "panda", X_OH, frame="acronym")
    assert len(scored) == len(planned)
    for a, b in zip(planned, scored):
        np.testing.assert_allclose(b.pose, a.pose, atol=1e-12)


@pytest.mark.parametrize("poses, message", [
    (np.zeros((2, 3, 4)), "shape"),
    (np.zeros((0, 4, 4)), "shape"),
    (np.zeros((1, 4, 4)), "not a rigid motion"),
    ([["a"] * 4] * 4, "numbers"),
    (None, "poses"),
    (3.0, "shape"),
])
def test_bad_poses(poses, message):
    with pytest.raises(ValueError, match=message):
        grasp.evaluate_poses(DATA / "can.obj", "panda", poses)


def test_bad_frame_and_file(tmp_path):
    with pytest.raises(ValueError, match="grasp or acronym"):
        grasp.evaluate_poses(DATA / "can.obj", "panda", np.eye(4)[np.newaxis], frame="hand")
    with pytest.raises(FileNotFoundError, match="does not exist"):
        grasp.evaluate_poses(DATA / "can.obj", "panda", tmp_path / "missing.npy")
