"""The child process of test_fuzz_types.py: calls every callable of one public name of grasp
with valid arguments and then with hostile values in each argument position and keyword, and
writes what each call raised as JSON. No pytest here (it would slow each child's start).

Usage: python3 fuzz_child.py NAME SCRATCH_DIR SUMMARY.json PROGRESS.txt (PROGRESS.txt names
each call before it is made, so the one that crashed or hung is known).
"""

import inspect
import json
import math
import os
import pathlib
import shutil
import sys
import types
import warnings

import numpy as np

import grasp

# as conftest.py finds them (not imported: it imports pytest)
SOURCE_DIR = pathlib.Path(os.environ.get("GRASP_SOURCE_DIR",
                                         pathlib.Path(__file__).resolve().parents[2]))
DATA = SOURCE_DIR / "data"

# the Python-protocol methods of the classes that are part of the API (other dunders are not)
DUNDERS = ("__getitem__", "__iter__", "__len__", "__repr__")

# exception types allowed besides ValueError and OSError: Python's own conventions for
# containers, and the result classes, whose constructors take the extension's JSON (documented
# only as results; a wrong document may raise what reading a dict raises)
ALLOWED = {
    "Plan.__getitem__": (TypeError, IndexError),
    "EvalResult": (Exception,),
    "Surface": (Exception,),
    "Contacts": (Exception,),
    "PlannedGrasp": (Exception,),
    "Plan": (Exception,),
    "Scene": (Exception,),
}

# keywords tried for a callable's **options (any other callable's: "bogus_option")
EXTRA_KEYWORDS = {
    "plan": ("mu", "gravity", "table", "sampler", "units", "robust_samples", "bogus_option"),
    "build_database": ("samples", "seed", "units", "bogus_option"),
    "evaluate_poses": ("mu", "mass", "units", "bogus_option"),
}


def hostile_values(scratch):
    """(label, value) pairs, fresh each call: wrong scalar types, NaN and inf, out-of-range
    integers, arrays of wrong shapes and dtypes, and paths that are no mesh, gripper or
    database (missing, a directory, a device, a FIFO)."""
    return [
        ("None", None), ("str", "bogus"), ("empty str", ""), ("str with NUL", "can.obj\0x"),
        ("bytes", b"\x00\xff"),
        ("dict", {"a": 1}), ("object()", object()), ("True", True), ("nan", math.nan),
        ("inf", math.inf), ("-inf", -math.inf), ("-1", -1), ("2**63", 2**63),
        ("-2**63-1", -2**63 - 1), ("1e300", 1e300),
        ("array (0,)", np.zeros(0)), ("array (0, 3)", np.zeros((0, 3))),
        ("array (5, 2)", np.ones((5, 2))), ("array (3, 3, 3)", np.ones((3, 3, 3))),
        ("object array (4, 3)", np.array([[object()] * 3] * 4, dtype=object)),
        ("complex array (4, 3)", np.full((4, 3), 1 + 1j)),
        ("str array (4, 3)", np.full((4, 3), "a")), ("nan array (4, 3)", np.full((4, 3), np.nan)),
        ("list of str", ["a", "b", "c"]), ("missing path", str(scratch / "missing.obj")),
        ("directory", str(scratch / "dir")), ("/dev/zero", "/dev/zero"),
        ("FIFO", str(scratch / "fifo")),
    ]


class Fixtures:
    """The valid objects the calls start from, made when first needed."""

    def __init__(self, scratch):
        self.data = DATA
        self.scratch = scratch
        self._made = {}

    def _once(self, key, make):
        if key not in self._made:
            self._made[key] = make()
        return self._made[key]

    @property
    def box(self):
        return self._once("box", lambda: grasp.Mesh.load(self.data / "box_2x2x5.obj"))

    @property
    def box_contacts(self):
        doc = json.loads((self.data / "box_4contacts.json").read_text())
        positions = np.array([c["position"] for c in doc["contacts"]], dtype=float)
        normals = np.array([c["normal"] for c in doc["contacts"]], dtype=float)
        return positions, normals

    @property
    def can(self):
        return self._once("can", lambda: grasp.Mesh.load(self.data / "can.obj"))

    @property
    def scene(self):
        return self._once("scene", lambda: grasp.Scene.load(self.data / "can_by_wall.yaml"))

    @property
    def gripper(self):
        return self._once("gripper", lambda: grasp.Gripper.load("panda"))

    @property
    def plan(self):
        return self._once("plan", lambda: grasp.plan(self.can, "panda", samples=30, top=2,
                                                     threads=1))

    @property
    def result(self):
        return self._once("result", lambda: grasp.evaluate(self.box, *self.box_contacts))

    @property
    def objects(self):
        def make():
            folder = self.scratch / "objects"
            folder.mkdir()
            shutil.copy(self.data / "can.obj", folder / "can.obj")
            return str(folder)
        return self._once("objects", make)

    @property
    def db_path(self):

        def make():
            path = str(self.scratch / "grasps.sqlite")
            grasp.build_database(self.objects, path, "panda", samples=10, top=2, threads=1)
            return path
        return self._once("db", make)

    @property
    def database(self):
        return self._once("database", lambda: grasp.Database(self.db_path))


# valid arguments of the callables that have required ones (or need cheap settings), by
# qualified name: a function of the fixtures giving (args, kwargs)
VALID_ARGS = {
    "evaluate": lambda f: ((f.box, *f.box_contacts), {}),
    "evaluate_many": lambda f: ((f.box, [f.box_contacts]), {"threads": 1}),
    "plan": lambda f: ((f.can, "panda"), {"samples": 10, "top": 1, "threads": 1}),
    "evaluate_poses": lambda f: ((f.can, "panda", f.plan[0].pose), {"threads": 1}),
    "build_database": lambda f: ((f.objects, str(f.scratch / "built.sqlite"), "panda"),
                                 {"samples": 10, "top": 1, "threads": 1}),
    "Mesh": lambda f: ((f.box.vertices, f.box.faces), {}),
    "Mesh.load": lambda f: ((f.data / "box_2x2x5.obj",), {}),
    "Gripper": lambda f: ((f.gripper._gripper,), {}),
    "Gripper.load": lambda f: (("panda",), {}),
    "Database": lambda f: ((f.db_path,), {}),
    "EvalResult": lambda f: ((f.result.as_dict(),), {}),
    "Surface": lambda f: (({"directions": f.result.surface.directions.tolist(),
                            "radius": f.result.surface.radius.tolist()},), {}),
    "Contacts": lambda f: ((f.plan[0].as_dict()["contacts"],), {}),
    "PlannedGrasp": lambda f: ((f.plan[0].as_dict(),), {}),
    "Plan": lambda f: ((f.plan.document,), {}),
    "Plan.__getitem__": lambda f: ((0,), {}),
    "Plan.report": lambda f: ((str(f.scratch / "plan_report"),), {}),
    "Database.report": lambda f: ((str(f.scratch / "db_report"),), {}),
    "GraspWarning": lambda f: (("a warning",), {}),
    "Scene": lambda f: ((f.scene._fields,), {}),
    "Scene.load": lambda f: ((f.data / "can_by_wall.yaml",), {}),
}

# an instance of each class, for its methods and properties
INSTANCES = {
    "Mesh": lambda f: f.box,
    "Gripper": lambda f: f.gripper,
    "Plan": lambda f: f.plan,
    "PlannedGrasp": lambda f: f.plan[0],
    "Contacts": lambda f: f.plan[0].contacts,
    "EvalResult": lambda f: f.result,
    "Surface": lambda f: f.result.surface,
    "Database": lambda f: f.database,
    "Scene": lambda f: f.scene,
}


def public_names(grasp):
    """The public names of the package: dir() without underscores and modules."""
    return sorted(name for name in dir(grasp) if not name.startswith("_") and
                  not isinstance(getattr(grasp, name), types.ModuleType))


def members(cls):
    """(name, kind) of a class's own public members: "call" (methods, classmethods,
    staticmethods, DUNDERS) or "get" (properties and slots)."""
    out = []
    for name, attr in vars(cls).items():
        if name.startswith("_") and name not in DUNDERS:
            continue
        if isinstance(attr, (property, types.MemberDescriptorType)):
            out.append((name, "get"))
        elif isinstance(attr, (types.FunctionType, classmethod, staticmethod)):
            out.append((name, "call"))
    return sorted(out)


def expected_callables(grasp, name):
    """The qualified names a child must cover for one public name."""
    obj = getattr(grasp, name)
    if not isinstance(obj, type):
        return {name}
    out = {name}
    out.update(f"{name}.{member}" for member, _ in members(obj))
    return out


# --- the child: calls every callable of one public name --------------------------------------

class Property:
    """A property or slot of an instance: read once (it takes no arguments)."""

    def __init__(self, instance, name):
        self.instance, self.name = instance, name


def calls(qualname, function, fixtures, scratch):
    """(label, thunk) of the valid call and of each hostile substitution."""
    if isinstance(function, Property):
        yield "valid arguments", lambda: getattr(function.instance, function.name)
        return
    make = VALID_ARGS.get(qualname)
    try:
        params = list(inspect.signature(function).parameters.values())
    except ValueError:  # a built-in's (GraspWarning's constructor): any positional arguments
        params = [inspect.Parameter("args", inspect.Parameter.VAR_POSITIONAL)]
    required = [p for p in params if p.default is p.empty and
                p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD, p.KEYWORD_ONLY)]
    if make is None and required:
        names = ", ".join(p.name for p in required)
        raise RuntimeError(f"{qualname} has required arguments ({names}): add its valid "
                           f"arguments to VALID_ARGS")
    valid = make or (lambda f: ((), {}))

    def valid_call():
        args, kwargs = valid(fixtures)
        return function(*args, **kwargs)
    yield "valid arguments", valid_call
    for index, param in enumerate(params):
        keys = [param.name]
        if param.kind == param.VAR_KEYWORD:
            keys = EXTRA_KEYWORDS.get(qualname, ("bogus_option",))
        for key in keys:
            for label, _ in hostile_values(scratch):
                def call(index=index, param=param, key=key, label=label):
                    args, kwargs = valid(fixtures)
                    args, kwargs = list(args), dict(kwargs)
                    value = dict(hostile_values(scratch))[label]
                    if param.kind == param.VAR_POSITIONAL:
                        args.append(value)
                    elif index < len(args) and param.kind not in (param.KEYWORD_ONLY,
                                                                 param.VAR_KEYWORD):
                        args[index] = value
                    else:
                        kwargs[key] = value
                    return function(*args, **kwargs)
                yield f"{key}={label}", call


def run_child(name, scratch, out_path, progress_path):
    """Covers every callable of one public name; writes a JSON summary to out_path."""
    warnings.simplefilter("ignore")
    (scratch / "dir").mkdir(exist_ok=True)
    if not (scratch / "fifo").exists():
        os.mkfifo(scratch / "fifo")
    fixtures = Fixtures(scratch)
    obj = getattr(grasp, name)
    targets = [(name, obj)]
    if isinstance(obj, type):
        instance = None
        for member, kind in members(obj):
            if instance is None:
                if name not in INSTANCES:
                    raise RuntimeError(f"{name} has public members: add an instance to INSTANCES")
                instance = INSTANCES[name](fixtures)
            if kind == "call":
                targets.append((f"{name}.{member}", getattr(instance, member)))
            else:
                targets.append((f"{name}.{member}", Property(instance, member)))
    summary = {"covered": [], "outcomes": {}, "unexpected": [], "invalid_valid": []}
    with open(progress_path, "w") as progress:
        for qualname, function in targets:
            summary["covered"].append(qualname)
            outcomes = summary["outcomes"].setdefault(qualname, {})
            allowed = (ValueError, OSError) + ALLOWED.get(qualname, ())
            for label, thunk in calls(qualname, function, fixtures, scratch):
                progress.write(f"{qualname}({label})\n")
                progress.flush()
                try:
                    thunk()
                    outcome = "returned"
                except Exception as e:  # the point: which Exception, never a signal
                    outcome = type(e).__name__
                    message = str(e)
                    what = f"{qualname}({label}): {outcome}: {message.splitlines()[:1]}"
                    if label == "valid arguments":
                        summary["invalid_valid"].append(what)
                    elif not isinstance(e, allowed):
                        summary["unexpected"].append(what)
                    elif qualname not in ALLOWED and ("\n" in message or not message):
                        summary["unexpected"].append(what + " (not one line)")
                outcomes[outcome] = outcomes.get(outcome, 0) + 1
    pathlib.Path(out_path).write_text(json.dumps(summary))


if __name__ == "__main__":
    run_child(sys.argv[1], pathlib.Path(sys.argv[2]), sys.argv[3], sys.argv[4])
