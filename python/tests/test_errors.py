"""Bad input raises ValueError or FileNotFoundError with the command's one-line message."""

import numpy as np
import pytest

import grasp
from conftest import DATA, run_cli


def cli_error(*args):
    done = run_cli(*args, check=False)
    assert done.returncode == 2, done.stderr
    return done.stderr.strip().split(": error: ", 1)[1]


def test_missing_mesh_file(tmp_path):
    missing = tmp_path / "missing.obj"
    with pytest.raises(FileNotFoundError) as e:
        grasp.Mesh.load(missing)
    assert str(e.value) == cli_error("eval", "--mesh", missing, "--contacts",
                                     DATA / "box_4contacts.json")


def test_unreadable_mesh(tmp_path):
    bad = tmp_path / "bad.obj"
    bad.write_text("this is not a mesh\n")
    with pytest.raises(ValueError) as e:
        grasp.Mesh.load(bad)
    assert str(e.value) == cli_error("eval", "--mesh", bad, "--contacts",
                                     DATA / "box_4contacts.json")


def test_bad_option_values(box_path, box_contacts):
    mesh = grasp.Mesh.load(box_path)
    for option, value in (("mu", -1), ("edges", 1000), ("directions", "grid:7"),
                          ("task_region", "sphere:0,0,0"), ("algorithm", "quick"),
                          ("gravity", (0, 0)), ("mu_disturbance", float("nan"))):
        with pytest.raises(ValueError) as e:
            grasp.evaluate(mesh, *box_contacts, **{option: value})
        # the command's message, naming the option by its keyword
        text = grasp._text(value)
        expected = cli_error("eval", "--mesh", box_path, "--contacts", DATA / "box_4contacts.json",
                             "--" + option.replace("_", "-") + "=" + text)
        assert str(e.value).split(": ", 1)[1] == expected.split(": ", 1)[1], option


def test_empty_task_region(box_path, box_contacts):
    with pytest.raises(ValueError, match="task-region"):
        grasp.evaluate(grasp.Mesh.load(box_path), *box_contacts, task_region="sphere:9,9,9,0.1")


def test_bad_arrays(box_path, box_contacts):
    mesh = grasp.Mesh.load(box_path)
    positions, normals = box_contacts
    with pytest.raises(ValueError, match=r"positions must be an \(N, 3\) array"):
        grasp.evaluate(mesh, positions[:, :2], normals)
    with pytest.raises(ValueError, match="rows for 4 positions"):
        grasp.evaluate(mesh, positions, normals[:3])
    with pytest.raises(ValueError, match="normal"):
        grasp.evaluate(mesh, positions, np.zeros((4, 3)))
    with pytest.raises(ValueError, match="not finite"):
        grasp.evaluate(mesh, positions + np.array([np.nan, 0, 0]), normals)
    with pytest.raises(ValueError, match="integer"):
        grasp.Mesh(mesh.vertices, mesh.faces.astype(float))
    with pytest.raises(ValueError, match="out of range"):
        grasp.Mesh(mesh.vertices, mesh.faces + 1)
    with pytest.raises(ValueError, match="out of range"):
        grasp.Mesh(mesh.vertices, mesh.faces - 1)
    with pytest.raises(ValueError, match="no faces"):
        grasp.Mesh(mesh.vertices, np.zeros((0, 3), dtype=int))
    with pytest.raises(ValueError, match="not finite|non-finite"):
        grasp.Mesh(mesh.vertices * np.inf, mesh.faces)
    with pytest.raises(ValueError, match=".vertices and .faces"):
        grasp.Mesh(object())


def test_plan_errors():
    with pytest.raises(ValueError, match="unknown option 'samplez'.*samples"):
        grasp.plan(DATA / "can.obj", "panda", samplez=3)
    with pytest.raises(ValueError, match="samples"):
        grasp.plan(DATA / "can.obj", "panda", samples=0)
    with pytest.raises(FileNotFoundError, match="no such file"):
        grasp.Gripper.load("no_such_gripper.yaml")
    with pytest.raises(ValueError) as e:
        grasp.Gripper.load("name: x\ntype: seven_fingers\n")
    assert "type" in str(e.value)


def test_plan_millimetre_mesh_refused(tmp_path):
    # the can in millimetres: the CLI's unit check
    mesh = grasp.Mesh.load(DATA / "can.obj")
    big = grasp.Mesh(mesh.vertices * 1000, mesh.faces, name="can_mm")
    with pytest.raises(ValueError, match="millimetres"):
        grasp.plan(big, "panda", samples=5)
    scaled = tmp_path / "can_mm.obj"
    lines = [f"v {x!r} {y!r} {z!r}" for x, y, z in mesh.vertices * 1000]
    lines += [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in mesh.faces]
    scaled.write_text("\n".join(lines) + "\n")
    back = grasp.Mesh.load(scaled, units="mm")
    # assimp reads OBJ coordinates as float32
    np.testing.assert_allclose(back.vertices, mesh.vertices, rtol=1e-6)


def test_database_errors(tmp_path):
    with pytest.raises(FileNotFoundError):
        grasp.Database(tmp_path / "none.sqlite")
    not_db = tmp_path / "text.sqlite"
    not_db.write_text("hello")
    with pytest.raises(ValueError):
        grasp.Database(not_db)
