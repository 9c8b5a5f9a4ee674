"""Plan.report and Database.report against `grasp report`: the same pages from the same data."""

import json
import os

import pytest

import grasp
from conftest import DATA, run_cli


def _pages(folder):
    return {name: (folder / name).read_bytes() for name in sorted(os.listdir(folder))
            if name.endswith(".html")}


def test_plan_report_writes_the_pages_of_grasp_report(tmp_path):
    planned = grasp.plan(DATA / "can.obj", "panda", samples=60, top=3, threads=1)
    index = planned.report(tmp_path / "py", top=3)
    assert index == str(tmp_path / "py" / "index.html")
    document = tmp_path / "plan.json"
    document.write_text(json.dumps(planned.document))
    run_cli("report", "--plan", document, "--top", "3", "--out", tmp_path / "cli", "--quiet")
    pages = _pages(tmp_path / "py")
    assert set(pages) == {"index.html", "can.html"}
    assert pages == _pages(tmp_path / "cli")


def test_database_report_writes_the_pages_of_grasp_report(tmp_path):
    objects = tmp_path / "objects"
    objects.mkdir()
    (objects / "can.obj").write_bytes((DATA / "can.obj").read_bytes())
    (objects / "bracket.obj").write_bytes((DATA / "bracket.obj").read_bytes())
    db = tmp_path / "grasps.sqlite"
    run_cli("db", "build", "--meshes", objects, "--db", db, "--samples", "60", "--top", "3",
            "--threads", "1", "--quiet")
    database = grasp.Database(db)
    database.report(tmp_path / "py")
    run_cli("report", "--db", db, "--out", tmp_path / "cli", "--quiet")
    pages = _pages(tmp_path / "py")
    assert set(pages) == {"index.html", "can.html", "bracket.html"}
    assert pages == _pages(tmp_path / "cli")
    # one object only
    database.report(tmp_path / "one", object="can")
    assert set(_pages(tmp_path / "one")) == {"index.html", "can.html"}


def test_report_bad_input(tmp_path):
    planned = grasp.plan(DATA / "can.obj", "panda", samples=30, top=1, threads=1)
    with pytest.raises(ValueError, match="top"):
        planned.report(tmp_path / "a", top=0)
    with pytest.raises(ValueError, match="path"):
        planned.report(3)
    (tmp_path / "full").mkdir()
    (tmp_path / "full" / "mine.txt").write_text("keep me")
    with pytest.raises(ValueError):
        planned.report(tmp_path / "full")
    assert (tmp_path / "full" / "mine.txt").read_text() == "keep me"
    db = tmp_path / "none.sqlite"
    with pytest.raises((ValueError, FileNotFoundError)):
        grasp.Database(db)
