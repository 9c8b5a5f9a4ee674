"""grasp.plan and grasp.Gripper against `grasp plan`."""

import json

import numpy as np
import pytest

import grasp
from conftest import DATA, run_cli


def test_same_seed_same_grasps_as_cli(tmp_path):
    out = tmp_path / "plan.json"
    run_cli("plan", "--mesh", DATA / "can.obj", "--gripper", "panda", "--samples", "60",
            "--top", "4", "--seed", "7", "--threads", "2", "--mu", "0.4", "--quiet", "--out", out)
    doc = json.loads(out.read_text())
    planned = grasp.plan(grasp.Mesh.load(DATA / "can.obj"), grasp.Gripper.load("panda"),
                         samples=60, top=4, seed=7, threads=1, mu=0.4)
    assert len(planned) == len(doc["grasps"]) > 0
    assert [g.as_dict() for g in planned] == doc["grasps"]
    # the document's blocks, but for timings and the output file
    assert planned.document["gripper"] == doc["gripper"]
    assert planned.document["object"]["name"] == doc["object"]["name"] == "can"
    for key, value in doc["params"].items():
        if key not in ("out", "threads", "mesh"):
            assert planned.params[key] == value, key
    assert planned.stats["candidates"] == doc["stats"]["candidates"]


def test_prune_switch_as_cli(tmp_path):
    # prune=False is --no-prune: nothing pruned, the same grasps as with pruning
    out = tmp_path / "plan.json"
    run_cli("plan", "--mesh", DATA / "can.obj", "--gripper", "panda", "--samples", "300",
            "--top", "3", "--seed", "2", "--threads", "1", "--no-prune", "--quiet", "--out", out)
    doc = json.loads(out.read_text())
    mesh = grasp.Mesh.load(DATA / "can.obj")
    full = grasp.plan(mesh, "panda", samples=300, top=3, seed=2, threads=1, prune=False)
    pruned = grasp.plan(mesh, "panda", samples=300, top=3, seed=2, threads=1)
    assert full.stats["pruned"] == doc["stats"]["pruned"] == 0
    assert full.stats["scored"] == doc["stats"]["scored"]
    assert pruned.stats["pruned"] > 0
    assert [g.as_dict() for g in full] == [g.as_dict() for g in pruned] == doc["grasps"]


def test_grasp_fields():
    planned = grasp.plan(DATA / "can.obj", "panda", samples=40, top=3, seed=2)
    g = planned[0]
    assert g.rank == 0 and g.score == g.metrics.min_radius_exact
    assert g.pose.shape == (4, 4) and g.pose.dtype == np.float64
    np.testing.assert_array_equal(g.pose[:3, 3], g.position)
    np.testing.assert_array_equal(g.pose[3], [0, 0, 0, 1])
    R = g.pose[:3, :3]
    np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-12)
    np.testing.assert_array_equal(R[:, 2], g.approach)
    assert g.quaternion_wxyz.shape == (4,) and g.quaternion_wxyz[0] >= 0
    assert g.contacts.positions.shape == (len(g.contacts), 3)
    assert g.contacts.normals.shape == g.contacts.tangents.shape == g.contacts.positions.shape
    assert g.width > 0 and g.metrics.force_closure
    assert g.metrics.surface is None
    assert [h.rank for h in planned] == list(range(len(planned)))


def test_gripper_load():
    panda = grasp.Gripper.load("panda")
    assert panda.name == "panda" and panda.type == "parallel_jaw"
    assert panda.max_span == pytest.approx(0.08)
    assert "max_opening" in panda.yaml
    # YAML text reads back as the same gripper
    again = grasp.Gripper.load(panda.yaml)
    assert again.yaml == panda.yaml
    assert set(grasp.Gripper.builtin()) >= {"generic", "panda", "hand3"}
    hand = grasp.Gripper.load("hand3")
    assert hand.type == "multi_finger"


def test_hand_plan_matches_cli(tmp_path):
    out = tmp_path / "hand.json"
    run_cli("plan", "--mesh", DATA / "can.obj", "--gripper", "hand3", "--samples", "30",
            "--top", "2", "--seed", "5", "--quiet", "--out", out)
    doc = json.loads(out.read_text())
    planned = grasp.plan(DATA / "can.obj", "hand3", samples=30, top=2, seed=5)
    assert [g.as_dict() for g in planned] == doc["grasps"]
    for g in planned:
        assert g.fingertips.shape[1] == 3


def test_long_mesh_warns_as_cli(tmp_path):
    # a 3 cm x 3 cm x 5 m rod: planned in meters, it reaches 2.5 units from its centroid
    corners = np.array([[x, y, z] for x in (-0.015, 0.015) for y in (-0.015, 0.015)
                        for z in (-2.5, 2.5)])
    faces = [[0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5], [0, 4, 5], [0, 5, 1],
             [2, 3, 7], [2, 7, 6], [0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3]]
    path = tmp_path / "rod.obj"
    path.write_text("".join(f"v {x!r} {y!r} {z!r}\n" for x, y, z in corners) +
                    "".join(f"f {a + 1} {b + 1} {c + 1}\n" for a, b, c in faces))
    mesh = grasp.Mesh.load(path)
    with pytest.warns(grasp.GraspWarning, match="reaches 2.5 units from its centroid") as caught:
        grasp.plan(mesh, "panda", samples=5, top=1)
    cli = run_cli("plan", "--mesh", path, "--samples", "5", "--top", "1", "--out",
                  tmp_path / "rod.json")
    assert str(caught[0].message) in cli.stderr


def test_cli_scene_out(tmp_path):
    # `grasp plan --scene-out`: the object, then one gripper per kept grasp in its own colour
    out, scene = tmp_path / "plan.json", tmp_path / "scene.ply"
    run_cli("plan", "--mesh", DATA / "can.obj", "--samples", "40", "--top", "3", "--seed", "2",
            "--quiet", "--out", out, "--scene-out", scene)
    kept = len(json.loads(out.read_text())["grasps"])
    lines = scene.read_text().splitlines()
    assert lines[0] == "ply" and f"and {kept} grippers at their grasps" in lines[2]
    count = int(next(l for l in lines if l.startswith("element vertex")).split()[2])
    start = lines.index("end_header") + 1
    colours = {tuple(l.split()[3:]) for l in lines[start:start + count]}
    assert len(colours) == kept + 1


def test_urdf_gripper_joints_match_cli(tmp_path):
    from conftest import SHARED, SOURCE_DIR
    if not (SHARED / "grippers/franka_hand/franka_hand.urdf").exists() and \
            not (SHARED / "grippers/franka_hand").exists():
        pytest.skip(f"SKIPPED: {SHARED}/grippers/franka_hand is absent")
    config = SOURCE_DIR / "configs/grippers/franka_hand_urdf.yaml"
    out = tmp_path / "urdf.json"
    run_cli("plan", "--mesh", DATA / "can.obj", "--gripper", config, "--samples", "40",
            "--top", "3", "--seed", "3", "--quiet", "--out", out)
    doc = json.loads(out.read_text())
    planned = grasp.plan(DATA / "can.obj", grasp.Gripper.load(str(config)), samples=40, top=3,
                         seed=3)
    assert len(planned) == len(doc["grasps"]) > 0
    assert [g.as_dict() for g in planned] == doc["grasps"]
    for g, d in zip(planned, doc["grasps"]):
        assert g.joints == d["joints"] and g.open_joints == d["open_joints"]
        assert set(g.joints) >= {"panda_finger_joint1", "panda_finger_joint2"}
        np.testing.assert_array_equal(g.root_pose, np.array(d["root_pose"]))
        np.testing.assert_array_equal(g.pregrasp_pose, np.array(d["pregrasp_pose"]))
        assert g.root_pose.shape == g.pregrasp_pose.shape == (4, 4)
        assert g.contacts.links == [c["link"] for c in d["contacts"]]
    # the box grippers have none of these
    box = grasp.plan(DATA / "can.obj", "panda", samples=20, top=1, seed=3)[0]
    assert box.joints is None and box.root_pose is None and box.contacts.links is None


def test_robust_scores_as_cli(tmp_path):
    # robust_samples: the same perturbations from Python and the command, stored per grasp
    out = tmp_path / "plan.json"
    run_cli("plan", "--mesh", DATA / "can.obj", "--gripper", "panda", "--samples", "60",
            "--top", "3", "--seed", "3", "--robust-samples", "6", "--quiet", "--out", out)
    doc = json.loads(out.read_text())
    planned = grasp.plan(grasp.Mesh.load(DATA / "can.obj"), "panda", samples=60, top=3, seed=3,
                         robust_samples=6, threads=1)
    assert len(planned) == len(doc["grasps"]) > 0
    for g, d in zip(planned, doc["grasps"]):
        assert g.robust == d["robust"]
        assert g.robust["samples"] == 6
        assert 0 <= g.robust["force_closure"] <= g.robust["touched"] <= 6
    assert grasp.plan(grasp.Mesh.load(DATA / "can.obj"), "panda", samples=20, top=1)[0].robust \
        is None
