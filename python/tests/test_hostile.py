"""Hostile input through Python (issue 25): each once took the interpreter down or ran out of
memory; each must now raise ValueError with one line."""

import os
import shutil

import pytest

import grasp
from conftest import DATA


def alias_bomb(levels):
    """YAML of nested anchors: level i lists ten aliases of level i - 1 (10^levels nodes)."""
    lines = ["name: bomb", "a0: &a0 [x]"]
    for i in range(1, levels + 1):
        lines.append(f"a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * 10) + "]")
    return "\n".join(lines) + "\n"


@pytest.mark.parametrize("threads", [-1, 1025, 100000, 2**40, 1.5, "2", True])
def test_evaluate_many_threads_out_of_range(box_path, box_contacts, threads):
    # threads=100000 segfaulted the interpreter, threads=-1 was accepted
    mesh = grasp.Mesh.load(box_path)
    with pytest.raises(ValueError, match=r"threads must be .*0\.\.\.1024"):
        grasp.evaluate_many(mesh, [box_contacts], threads=threads)


def test_evaluate_many_threads_in_range(box_path, box_contacts):
    mesh = grasp.Mesh.load(box_path)
    one = grasp.evaluate_many(mesh, [box_contacts] * 3, threads=1)
    many = grasp.evaluate_many(mesh, [box_contacts] * 3, threads=1024)
    assert [r.epsilon for r in one] == [r.epsilon for r in many]


def test_gripper_yaml_alias_bomb():
    # 387M nodes from 330 bytes ended in std::bad_alloc
    text = alias_bomb(8)
    assert len(text) < 600
    with pytest.raises(ValueError, match="more than 100000 YAML nodes"):
        grasp.Gripper.load(text)


def test_deep_urdf(tmp_path):
    # 50,000 nested elements crashed tinyxml (SIGSEGV) and the interpreter with it
    urdf = tmp_path / "deep.urdf"
    urdf.write_text('<robot name="r"><link name="a"/>' + "<g>" * 50000 + "</g>" * 50000 +
                    "</robot>\n")
    text = f"name: deep\ntype: parallel_jaw\nurdf: {urdf}\ntcp: {{link: a, xyz: [0, 0, 0]}}\n"
    with pytest.raises(ValueError, match="XML elements nest deeper than 100 levels"):
        grasp.Gripper.load(text)


def test_urdf_fifo(tmp_path):
    # a FIFO as the URDF hung forever
    fifo = tmp_path / "fifo.urdf"
    os.mkfifo(fifo)
    text = f"name: f\ntype: parallel_jaw\nurdf: {fifo}\ntcp: {{link: a, xyz: [0, 0, 0]}}\n"
    with pytest.raises(ValueError, match="is not a regular file"):
        grasp.Gripper.load(text)


def test_wrong_types_are_value_errors(box_path, box_contacts, tmp_path):
    # AttributeError '_mesh', KeyError, TypeError (pybind11's "incompatible function
    # arguments") and a truthy 'no' before
    mesh = grasp.Mesh.load(box_path)
    with pytest.raises(ValueError, match="mesh must be a grasp.Mesh or a path, got NoneType"):
        grasp.plan(None)
    with pytest.raises(ValueError, match="mesh must be a grasp.Mesh or a path, got int"):
        grasp.evaluate(3, *box_contacts)
    with pytest.raises(ValueError, match="gripper must be a grasp.Gripper, a name or a path"):
        grasp.plan(mesh, gripper=7)
    positions, _ = box_contacts
    with pytest.raises(ValueError, match=r"needs 'positions' and 'normals' \(missing: normals\)"):
        grasp.evaluate_many(mesh, [{"positions": positions}])
    with pytest.raises(ValueError, match="prune must be True or False, got 'no'"):
        grasp.plan(mesh, samples=10, prune="no")
    objects = tmp_path / "objects"
    objects.mkdir()
    shutil.copy(box_path.parent / "can.obj", objects / "can.obj")
    db = tmp_path / "g.sqlite"
    grasp.build_database(objects, db, "panda", samples=20, top=1, threads=1)
    with pytest.raises(ValueError, match="run must be a run id"):
        grasp.Database(db).results(run="one")


def test_mesh_with_huge_coordinates():
    # 1e308 said "zero area": the area overflowed
    import numpy as np
    vertices = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1e308]], dtype=float)
    faces = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    with pytest.raises(ValueError, match="beyond 1e9"):
        grasp.Mesh(vertices, faces)


def test_database_fifo(tmp_path):
    # a FIFO as the database hung forever in SQLite's first read (found by test_fuzz_types.py)
    fifo = tmp_path / "fifo.sqlite"
    os.mkfifo(fifo)
    for path in (fifo, "/dev/zero"):
        with pytest.raises(ValueError, match=r"is not a regular file \(a FIFO"):
            grasp.Database(path)


def test_build_database_empty_db_path(tmp_path):
    # an empty path was a RuntimeError (std::filesystem's "cannot make absolute path")
    objects = tmp_path / "objects"
    objects.mkdir()
    shutil.copy(DATA / "can.obj", objects / "can.obj")
    with pytest.raises(ValueError, match=r"^--db '': an empty path \(give the database file\)$"):
        grasp.build_database(objects, "", samples=10)


def test_wrong_types_found_by_the_fuzz(box_path, box_contacts, tmp_path):
    # each was a RecursionError, a TypeError or silently accepted (test_fuzz_types.py)
    import numpy as np
    mesh = grasp.Mesh.load(box_path)
    positions, normals = box_contacts
    cases = [
        # RecursionError: an option value that is no number, string or sequence
        (lambda: grasp.evaluate(mesh, *box_contacts, gravity=object()),
         "gravity: must be a number, a string or a sequence of numbers, not object"),
        (lambda: grasp.plan(mesh, samples={"a": 1}), "samples: must be a number"),
        # TypeError: float(None), os.fspath(None), iterating None, int(None) in pybind11
        (lambda: grasp.evaluate(mesh, *box_contacts, contact_tolerance=None),
         "contact_tolerance must be a number, got None"),
        (lambda: grasp.Mesh.load(None), "path must be a path"),
        (lambda: grasp.Gripper.load(3), "gripper must be a path"),
        (lambda: grasp.Database(b"x"), "database must be a path"),
        (lambda: grasp.build_database(None, tmp_path / "g.sqlite"), "meshes must be a path"),
        (lambda: grasp.evaluate_many(mesh, None), "grasps must be a sequence"),
        (lambda: grasp.evaluate_many(mesh, [5]), "a grasp is"),
        (lambda: grasp.Gripper(None), r"use Gripper.load"),
        # accepted: a NaN or negative tolerance, a complex array, a truthy strict
        (lambda: grasp.evaluate(mesh, *box_contacts, contact_tolerance=float("nan")),
         "contact_tolerance nan: must be a finite number > 0"),
        (lambda: grasp.evaluate(mesh, *box_contacts, contact_tolerance=-1),
         "contact_tolerance -1.0: must be a finite number > 0"),
        (lambda: grasp.evaluate(mesh, positions + 1j, normals), r"complex numbers \(complex128\)"),
        (lambda: grasp.Mesh(mesh.vertices + 0j, mesh.faces), "complex numbers"),
        (lambda: grasp.evaluate(mesh, *box_contacts, strict="no"),
         "strict must be True or False, got 'no'"),
        # a NUL ended the message, or the path opened ('can.obj\0x' loaded can.obj)
        (lambda: grasp.evaluate(mesh, *box_contacts, algorithm="fa\0st"),
         r"algorithm 'fa\\x00st': holds a NUL character"),
        (lambda: grasp.Mesh.load(DATA / "can.obj\0x"), "a path cannot hold a NUL character"),
        # a multi-line message (an array's repr)
        (lambda: grasp.evaluate_many(mesh, [box_contacts], threads=np.ones((3, 3))),
         r"got an array of shape \(3, 3\) and dtype float64$"),
    ]
    for call, message in cases:
        with pytest.raises(ValueError, match=message) as e:
            call()
        assert "\n" not in str(e.value)


def test_database_queries_found_by_the_fuzz(tmp_path):
    # top=2**63 and min_score="x" were pybind11's "incompatible function arguments"
    objects = tmp_path / "objects"
    objects.mkdir()
    shutil.copy(DATA / "can.obj", objects / "can.obj")
    db = tmp_path / "g.sqlite"
    grasp.build_database(objects, db, "panda", samples=20, top=1, threads=1)
    for kwargs, message in (({"top": 2**63}, r"top \(0: all\) must be in 0...2147483647"),
                            ({"top": -1}, "top .* must be in 0"),
                            ({"top": None}, "top .* must be an integer"),
                            ({"run": 2**63}, "run must be a run id"),
                            ({"min_score": "x"}, "min_score must be a number, got 'x'")):
        with pytest.raises(ValueError, match=message):
            grasp.Database(db).results(**kwargs)
        with pytest.raises(ValueError, match=message):
            grasp.Database(db).grasps(**kwargs)
