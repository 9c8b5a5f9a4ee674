"""grasp.Scene and grasp.plan(scene=...) against `grasp plan --scene`."""

import json

import numpy as np
import pytest

import grasp
from conftest import DATA, run_cli

SCENE = DATA / "can_by_wall.yaml"


def test_scene_load_reads_the_file():
    scene = grasp.Scene.load(SCENE)
    assert scene.path == str(SCENE)
    assert scene.frame == "W"
    np.testing.assert_array_equal(scene.X_WO, np.eye(4))
    assert scene.object_mesh.endswith("can.obj") and scene.object_units is None
    assert [o["kind"] for o in scene.obstacles] == ["box"]
    # the wall's centre, as the file gives it
    np.testing.assert_array_equal(scene.obstacles[0]["X_WB"][:3, 3], [0.048, 0, 0.15])
    np.testing.assert_array_equal(scene.support, [0, 0, 1, 0])
    assert scene.mesh().info["triangles"] > 0
    assert "1 obstacles" in repr(scene)


def test_plan_in_a_scene_as_cli(tmp_path):
    out = tmp_path / "plan.json"
    run_cli("plan", "--scene", SCENE, "--samples", "300", "--top", "5", "--seed", "3",
            "--threads", "1", "--quiet", "--out", out)
    doc = json.loads(out.read_text())
    for scene in (SCENE, grasp.Scene.load(SCENE)):
        planned = grasp.plan(scene=scene, samples=300, top=5, seed=3, threads=1)
        assert len(planned) == len(doc["grasps"]) > 0
        assert [g.as_dict() for g in planned] == doc["grasps"]
        assert planned.document["scene"] == doc["scene"]
        assert planned.params["scene"] == doc["params"]["scene"] == str(SCENE)
        assert planned.params["table"] == doc["params"]["table"]
        assert planned.stats["rejections"] == doc["stats"]["rejections"]
        assert planned.stats["rejections"]["collision_obstacle"] > 0
    # the scene changes the grasps: alone, the can keeps grasps that reach into the wall
    alone = grasp.plan(DATA / "can.obj", samples=300, top=5, seed=3, threads=1)
    assert alone.stats["rejections"]["collision_obstacle"] == 0
    assert "scene" not in alone.document


def test_scene_errors(tmp_path):
    with pytest.raises(ValueError, match="both given"):
        grasp.plan(DATA / "can.obj", scene=SCENE, samples=10)
    with pytest.raises(ValueError, match="mesh must be a grasp.Mesh or a path, got NoneType"):
        grasp.plan(samples=10)
    with pytest.raises(ValueError, match="both given"):
        grasp.plan(scene=SCENE, samples=10, table=(0, 0, 1, 0))
    bad = tmp_path / "bad.yaml"
    bad.write_text(f"object: {{mesh: {DATA / 'can.obj'}, pose: [0, 0, 0, 2, 0, 0, 0]}}\n")
    with pytest.raises(ValueError, match="object.pose"):
        grasp.Scene.load(bad)
    with pytest.raises(FileNotFoundError):
        grasp.Scene.load(tmp_path / "nowhere.yaml")
