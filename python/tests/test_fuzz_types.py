"""Wrong types and shapes at every public callable (issue 25): each call raises an Exception
(ValueError or OSError where the docs promise it) or returns, and never takes the interpreter
down with a signal or hangs.

The public API is found at run time: every name of dir(grasp) without a leading underscore that
is not a module, with the constructors, classmethods, staticmethods, methods and properties of
its classes. Each callable is called once with valid arguments (fuzz_child.VALID_ARGS, the one
list to edit for a new callable with required arguments) and then with every hostile value of
fuzz_child.hostile_values() in each argument position and keyword in turn. The calls of one
public name run in a child process (fuzz_child.py), so a segfault or abort shows as a negative
exit code and a hang as the child's timeout, with the call that was running named.
"""

import json
import os
import pathlib
import signal
import subprocess
import sys

import pytest

import grasp
from fuzz_child import expected_callables, public_names

CHILD = pathlib.Path(__file__).resolve().parent / "fuzz_child.py"
CHILD_TIMEOUT = 60  # s, per public name

NAMES = public_names(grasp)


def run_name(name, tmp_path):
    """Runs the child for one public name; returns its summary after checking its exit."""
    out, progress = tmp_path / "summary.json", tmp_path / "progress.txt"
    command = [sys.executable, str(CHILD), name, str(tmp_path), str(out), str(progress)]
    # the package this process imported, whatever the folder (PYTHONPATH may be relative)
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(
        [str(pathlib.Path(grasp.__file__).resolve().parents[1])] +
        [str(pathlib.Path(p).resolve()) for p in env.get("PYTHONPATH", "").split(os.pathsep) if p])
    try:
        done = subprocess.run(command, capture_output=True, text=True, timeout=CHILD_TIMEOUT,
                              cwd=tmp_path, env=env)
    except subprocess.TimeoutExpired:
        last = progress.read_text().splitlines()[-1:] if progress.exists() else []
        pytest.fail(f"{name}: no answer within {CHILD_TIMEOUT} s, in {last}")
    if done.returncode != 0:
        last = progress.read_text().splitlines()[-1:] if progress.exists() else []
        how = (f"signal {signal.Signals(-done.returncode).name}" if done.returncode < 0
               else f"exit code {done.returncode}")
        pytest.fail(f"{name}: the child ended with {how} in {last}:\n{done.stderr[-3000:]}")
    # nothing printed by the library or a third party
    assert done.stdout == "" and done.stderr == "", (done.stdout, done.stderr)
    return json.loads(out.read_text())


def test_the_api_is_found():
    # the test cannot silently cover nothing: __all__'s names are found, and more than a few
    assert set(grasp.__all__) <= set(NAMES)
    assert len(NAMES) >= 13


COVERED = {}  # the callables each child covered, by public name


@pytest.mark.parametrize("name", NAMES)
def test_hostile_arguments_raise_exceptions(name, tmp_path):
    summary = run_name(name, tmp_path)
    expected = expected_callables(grasp, name)
    assert set(summary["covered"]) >= expected
    assert not summary["invalid_valid"], summary["invalid_valid"]
    assert not summary["unexpected"], "\n".join(summary["unexpected"])
    COVERED[name] = summary["covered"]
    # the exception types met, by callable (pytest -s shows them)
    print(name, json.dumps(summary["outcomes"]))


def test_every_public_name_was_covered():
    if set(COVERED) != set(NAMES):
        pytest.skip("needs the whole file (a -k selection ran)")
    assert sum(len(covered) for covered in COVERED.values()) >= len(NAMES)

