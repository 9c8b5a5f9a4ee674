"""Grasp evaluation and planning by disturbance-force rejection (Strandberg & Wahlberg).

A thin layer over the C++ library: the same loading, cleaning, validation, warnings and
numbers as the ``grasp`` command. Results carry the field names of ``grasp eval`` and
``grasp plan`` (README.md lists them), with numpy arrays for vectors, poses and surfaces.

Frames: O is the mesh's frame; contact positions are in O and normals point into the object;
a planned grasp's ``pose`` is X_OG, the gripper frame G in O.

Errors: bad input raises ValueError (FileNotFoundError for a missing file) with the command's
one-line message. Warnings (an open mesh, a contact off the surface, ...) go through Python's
``warnings`` module as GraspWarning.
"""

import collections.abc
import json
import math
import numbers
import os
import warnings as _warnings

import numpy as np

from . import _grasp

__version__ = _grasp.__version__

__all__ = [
    "Contacts",
    "Database",
    "EvalResult",
    "GraspWarning",
    "Gripper",
    "Mesh",
    "Plan",
    "PlannedGrasp",
    "Scene",
    "Surface",
    "build_database",
    "evaluate",
    "evaluate_many",
    "evaluate_poses",
    "plan",
]


class GraspWarning(UserWarning):
    """A warning of the library, worded as the ``grasp`` command prints it."""


def _emit(messages):
    for message in messages:
        _warnings.warn(message, GraspWarning, stacklevel=3)


def _text(value, key="value"):
    """A value as the command line writes it: numbers exactly (repr), paths as text, sequences
    comma-separated; ValueError naming ``key`` for anything else (a dict, bytes, a complex)."""
    if isinstance(value, str):
        if "\0" in value:  # C++ messages would end at it
            raise ValueError(f"{key} {value!r}: holds a NUL character")
        return value
    if isinstance(value, (bool, np.bool_)):
        return "true" if value else "false"
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        return repr(float(value))
    if isinstance(value, os.PathLike):
        return _path(value, key)
    if isinstance(value, np.ndarray) or (isinstance(value, collections.abc.Sequence) and
                                         not isinstance(value, (bytes, bytearray))):
        return ",".join(_text(item, key) for item in np.asarray(value, dtype=object).ravel())
    raise ValueError(f"{key}: must be a number, a string or a sequence of numbers, not "
                     f"{type(value).__name__}")


def _options(**values):
    return {key: _text(value, key) for key, value in values.items() if value is not None}


def _path(value, what):
    """``value`` (a str or an os.PathLike) as a str, else ValueError naming ``what``."""
    path = os.fspath(value) if isinstance(value, os.PathLike) else value
    if not isinstance(path, str):
        raise ValueError(f"{what} must be a path (a str or os.PathLike), got "
                         f"{type(value).__name__}")
    if "\0" in path:  # the file opened would be the part before it
        raise ValueError(f"{what} {path!r}: a path cannot hold a NUL character")
    return path


def _real(value, what):
    """``value`` (a real number, not a bool) as a float, else ValueError naming ``what``."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise ValueError(f"{what} must be a number, got {_shown(value)}")
    return float(value)


def _tolerance(value):
    """``contact_tolerance`` as ``grasp eval --contact-tolerance`` takes it: finite, > 0."""
    tolerance = _real(value, "contact_tolerance")
    if not (math.isfinite(tolerance) and tolerance > 0):
        raise ValueError(f"contact_tolerance {tolerance!r}: must be a finite number > 0")
    return tolerance


def _integer(value, what, low, high):
    """``value`` as an int in low..high, else ValueError naming ``what``."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Integral):
        raise ValueError(f"{what} must be an integer in {low}...{high}, got {_shown(value)}")
    if not low <= value <= high:
        raise ValueError(f"{what} must be in {low}...{high}, got {value}")
    return int(value)


def _mesh_of(mesh):
    """``mesh`` as a Mesh: one already, or loaded from a path; else ValueError."""
    if isinstance(mesh, (str, os.PathLike)):
        return Mesh.load(mesh)
    if not isinstance(mesh, Mesh):
        raise ValueError(f"mesh must be a grasp.Mesh or a path, got {type(mesh).__name__}")
    return mesh


def _gripper_of(gripper):
    """A Gripper, or what Gripper.load takes, as a Gripper; ValueError for anything else."""
    if isinstance(gripper, Gripper):
        return gripper
    if not isinstance(gripper, (str, os.PathLike)):
        raise ValueError(f"gripper must be a grasp.Gripper, a name or a path, got "
                         f"{type(gripper).__name__}")
    return Gripper.load(gripper)


def _shown(value):
    """``value`` for a one-line message: the repr of a short scalar, else its type."""
    if value is None or isinstance(value, (str, numbers.Number)):
        text = repr(value)
        if len(text) <= 60 and "\n" not in text:
            return text
    if isinstance(value, np.ndarray):
        return f"an array of shape {value.shape} and dtype {value.dtype}"
    return f"a {type(value).__name__}"


def _flag(value, name):
    """``value`` as a bool: True or False (numpy's too), not a string or a number."""
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    raise ValueError(f"{name} must be True or False, got {_shown(value)}")


def _thread_count(threads):
    """``threads`` as an int in 0..1024, else ValueError."""
    if isinstance(threads, bool) or not isinstance(threads, numbers.Integral):
        raise ValueError(f"threads must be an integer in 0...1024 (0: every core), got "
                         f"{_shown(threads)}")
    if not 0 <= threads <= 1024:
        raise ValueError(f"threads must be in 0...1024 (0: every core), got {threads}")
    return int(threads)


def _number(value):
    """A JSON number; null (a radius where S is open) reads as +inf."""
    return math.inf if value is None else value


def _vector(value, dtype=np.float64):
    if value is None:
        return None
    return np.array([math.nan if v is None else v for v in value], dtype=dtype)


def _rows(value, columns):
    if not value:
        return np.zeros((0, columns), dtype=np.float64)
    return np.array([[math.nan if v is None else v for v in row] for row in value], np.float64)


class Mesh:
    """An object mesh, cleaned and checked as ``grasp eval --mesh`` does.

    ``Mesh(vertices, faces)`` takes a float (N, 3) array of positions and an integer (M, 3)
    array of vertex indices, or one object with ``.vertices`` and ``.faces`` (a trimesh mesh,
    for instance). ``Mesh.load(path)`` reads a file (OBJ, STL, PLY, OFF, ...). Either way
    duplicate vertices are merged, zero-area triangles and unused vertices dropped and the
    triangles oriented outward; warnings (an open or non-manifold mesh, reoriented triangles)
    are issued as GraspWarning. The evaluator's object model (hull, cones, centroid) is built
    once, here, and shared by every evaluation and plan of the mesh.

    Raises ValueError for arrays of the wrong shape or type, an index out of range or a mesh
    that cannot be evaluated (no volume, not finite), FileNotFoundError for a missing file.
    """

    __slots__ = ("_mesh",)

    def __init__(self, vertices, faces=None, *, name="<arrays>"):
        if faces is None:
            if not (hasattr(vertices, "vertices") and hasattr(vertices, "faces")):
                raise ValueError(
                    "Mesh(vertices, faces): give two (N, 3) arrays, or one object with "
                    ".vertices and .faces (a trimesh mesh)")
            vertices, faces = vertices.vertices, vertices.faces
        try:
            v = _real_array(vertices)
        except (TypeError, ValueError) as e:
            raise ValueError(f"vertices must be a float (N, 3) array ({e})") from None
        f = np.asarray(faces)
        if f.size > 0 and not np.issubdtype(f.dtype, np.integer):
            raise ValueError(f"faces must hold integer vertex indices, not {f.dtype}")
        self._mesh = _grasp.Mesh.from_arrays(v, f.astype(np.int64, copy=False), str(name))
        _emit(self._mesh.warnings)

    @classmethod
    def load(cls, path, *, units="auto"):
        """Loads a mesh file. ``units`` ("auto", "m", "cm", "mm", as ``grasp plan --units``)
        divides the coordinates by 1, 100 or 1000 so that planning works in meters."""
        mesh = cls.__new__(cls)
        mesh._mesh = _grasp.Mesh.load(_path(path, "path"), _options(units=units))
        _emit(mesh._mesh.warnings)
        return mesh

    @property
    def vertices(self):
        """(V, 3) float64 vertex positions in O, after cleaning."""
        return self._mesh.vertices

    @property
    def faces(self):
        """(F, 3) int64 vertex indices, counter-clockwise seen from outside."""
        return self._mesh.faces

    @property
    def path(self):
        """The file the mesh was loaded from (or the name given to Mesh(...))."""
        return self._mesh.path

    @property
    def info(self):
        """The ``mesh`` block of ``grasp eval``'s output as a dict: sizes, topology, what the
        loader merged and dropped, area, volume, centroid, r_max."""
        return self._mesh.info

    @property
    def warnings(self):
        """The warnings issued when the mesh was made, one line each."""
        return list(self._mesh.warnings)

    @property
    def centroid(self):
        """(3,) the torque origin R (volume centroid of a closed mesh), in O."""
        return _vector(self.info["centroid"])

    def __repr__(self):
        info = self.info
        return (f"grasp.Mesh({info['path']!r}, {info['vertices']} vertices, "
                f"{info['triangles']} triangles, closed={info['closed']})")


class Surface:
    """The disturbance-force surface S on a direction set: ``directions`` (D, 3) unit vectors
    in O and ``radius`` (D,) the largest force along each that the grasp resists (+inf where S
    is open), in units of the total grip normal force."""

    __slots__ = ("directions", "radius")

    def __init__(self, fields):
        self.directions = _rows(fields["directions"], 3)
        self.radius = np.array([_number(r) for r in fields["radius"]], dtype=np.float64)

    def points(self):
        """(D, 3) the surface's points radius * direction (inf where open)."""
        return self.directions * self.radius[:, None]


_NUMBER_FIELDS = ("epsilon", "torque_scale", "gws_volume", "min_radius", "min_radius_exact",
                  "volume")


class EvalResult:
    """One grasp's evaluation, with the field names of a ``grasp eval`` result.

    Attributes: status ("ok", "wrench_set_flat", "hull_failed", "offset_not_resistible"),
    message (non-ok statuses), num_contacts, force_closure, offset_resistible,
    num_hyperplanes, epsilon, torque_scale, gws_volume, min_radius, min_radius_exact,
    worst_direction ((3,) or None), worst_vertex (int or None), closed, volume, volume_method,
    num_directions, num_vertices, centroid ((3,)), surface (a Surface; planned grasps' metrics
    have none) and params (the ``params`` block: every value used). Radii are in units of the
    total grip normal force; null radii of the JSON read as +inf.
    """

    def __init__(self, fields):
        self._fields = fields
        self.name = fields.get("name")
        self.message = fields.get("message", "")
        for key, value in fields.items():
            if key in _NUMBER_FIELDS:
                value = _number(value)
            elif key in ("worst_direction", "centroid"):
                value = _vector(value)
            elif key == "surface":
                value = Surface(value)
            setattr(self, key, value)
        if "surface" not in fields:
            self.surface = None

    def as_dict(self):
        """The result exactly as ``grasp eval`` writes it (JSON values), with the document's
        ``params`` block under "params"."""
        return dict(self._fields)

    def __repr__(self):
        return (f"grasp.EvalResult(status={self.status!r}, force_closure={self.force_closure}, "
                f"min_radius_exact={self.min_radius_exact!r}, volume={self.volume!r}, "
                f"epsilon={self.epsilon!r})")


def _real_array(value):
    """``value`` as a float64 array; TypeError for complex numbers (whose imaginary parts a
    conversion would drop), TypeError or ValueError for what is no number."""
    array = np.asarray(value)
    if array.dtype.kind == "c":
        raise TypeError(f"complex numbers ({array.dtype})")
    return np.asarray(array, dtype=np.float64)


def _float_array(value, what):
    try:
        return _real_array(value)
    except (TypeError, ValueError) as e:
        raise ValueError(f"{what} must be a float (K, 3) array ({e})") from None


def _grasp_arrays(grasp):
    """(positions, normals, tangents) of one grasp given as a tuple, a dict or a result."""
    if isinstance(grasp, PlannedGrasp):
        grasp = grasp.contacts
    patches = shares = None
    if isinstance(grasp, Contacts):
        items = (grasp.positions, grasp.normals, grasp.tangents)
        patches, shares = grasp.patches, grasp.shares
    elif isinstance(grasp, dict):
        missing = [key for key in ("positions", "normals") if key not in grasp]
        if missing:
            raise ValueError(f"a grasp dict needs 'positions' and 'normals' (missing: "
                             f"{', '.join(missing)})")
        items = (grasp["positions"], grasp["normals"], grasp.get("tangents"))
        patches, shares = grasp.get("patches"), grasp.get("shares")
    else:
        try:
            items = tuple(grasp)
        except TypeError:
            raise ValueError(f"a grasp is (positions, normals[, tangents]), a dict, Contacts or a "
                             f"PlannedGrasp, not {type(grasp).__name__}") from None
        if len(items) == 2:
            items = items + (None,)
        if len(items) != 3:
            raise ValueError("a grasp is (positions, normals) or (positions, normals, tangents)")
    names = ("positions", "normals", "tangents")
    arrays = tuple(None if a is None else _float_array(a, name) for a, name in zip(items, names))
    if patches is not None:
        patches = np.asarray(patches, dtype=np.int64)
    if shares is not None:
        shares = np.asarray(shares, dtype=np.float64)
    return arrays + (patches, shares)


def evaluate_many(mesh, grasps, *, mu=0.3, edges=8, mu_disturbance=1.5, gravity=(0, 0, 0),
                  offset_wrench=None, directions="grid:10", task_region="all",
                  algorithm="fast", buckets=None, threads=0, contact_tolerance=0.01,
                  strict=False):
    """Evaluates many grasps of one mesh with one parameter set, as ``grasp eval`` evaluates a
    contacts file of several grasps.

    ``grasps`` is a sequence of (positions, normals[, tangents]) tuples of (K, 3) arrays (in O,
    normals pointing into the object), dicts with those keys, Contacts or PlannedGrasps. The
    mesh's object model was built once when the Mesh was made; the disturbance set (the task
    region's vertices and cones) and the direction set are built once per call, and the grasps
    are evaluated in parallel on ``threads`` OpenMP threads (0: every core), one workspace per
    thread, with the GIL released, so other Python threads run meanwhile. Results keep the
    input order and do not depend on ``threads``.

    The keywords are ``grasp eval``'s options of the same names (``grasp eval --help``).
    Contacts off the surface or with outward normals are warned about (errors with
    ``strict``). Returns a list of EvalResult. Raises ValueError with the command's message.
    """
    mesh = _mesh_of(mesh)
    threads = _thread_count(threads)
    if isinstance(grasps, (str, bytes, dict)) or not isinstance(grasps, collections.abc.Iterable):
        raise ValueError(f"grasps must be a sequence of grasps, got {type(grasps).__name__}")
    arrays = [_grasp_arrays(g) for g in grasps]
    results, messages = _grasp.evaluate_many(
        mesh._mesh, arrays,
        _options(mu=mu, edges=edges, mu_disturbance=mu_disturbance, gravity=gravity,
                 offset_wrench=offset_wrench, directions=directions, task_region=task_region,
                 algorithm=algorithm, buckets=buckets),
        threads, _tolerance(contact_tolerance), _flag(strict, "strict"))
    _emit(messages)
    return [EvalResult(r) for r in results]


def evaluate(mesh, positions, normals, tangents=None, *, mu=0.3, edges=8, mu_disturbance=1.5,
             gravity=(0, 0, 0), offset_wrench=None, directions="grid:10", task_region="all",
             algorithm="fast", buckets=None, contact_tolerance=0.01, strict=False):
    """Evaluates one grasp: force closure, epsilon, GWS volume and the disturbance-force
    surface S, as ``grasp eval`` does.

    ``positions`` and ``normals`` are (K, 3) arrays in O (normals pointing into the object);
    ``tangents`` (K, 3) optionally sets each friction pyramid's first edge. ``mu`` (friction
    coefficient), ``edges`` (pyramid edges), ``mu_disturbance`` (inf: every vertex eligible),
    ``gravity`` (force at the centroid, in units of the total grip normal force),
    ``offset_wrench`` (6 numbers, force and torque about the centroid), ``directions``
    ("grid:DEG" or "geodesic:LEVEL"), ``task_region`` ("all", "box:...", "sphere:...",
    "vertices:...") and ``algorithm`` ("fast", "paper", "naive") are ``grasp eval``'s options.
    Returns an EvalResult. Raises ValueError with the command's message.
    """
    return evaluate_many(
        mesh, [(positions, normals, tangents)], mu=mu, edges=edges,
        mu_disturbance=mu_disturbance, gravity=gravity, offset_wrench=offset_wrench,
        directions=directions, task_region=task_region, algorithm=algorithm, buckets=buckets,
        threads=1, contact_tolerance=contact_tolerance, strict=strict)[0]


class Gripper:
    """A gripper: a built-in one by name ("generic", "panda", "hand3", "hand4", "hand5"), a
    gripper YAML file, or YAML text (README.md, "Grippers")."""

    __slots__ = ("_gripper",)

    def __init__(self, loaded):
        if not isinstance(loaded, _grasp.Gripper):
            raise ValueError("Gripper(...) takes a loaded gripper: use Gripper.load(name_or_yaml)")
        self._gripper = loaded

    @classmethod
    def load(cls, name_or_yaml):
        """Loads a gripper as ``grasp plan --gripper`` does; text with a line break is read
        as YAML. Raises ValueError (FileNotFoundError for a missing file)."""
        return cls(_grasp.Gripper.load(_path(name_or_yaml, "gripper")))

    @staticmethod
    def builtin():
        """The names of the built-in grippers."""
        return list(_grasp.builtin_grippers())

    name = property(lambda self: self._gripper.name, doc="The gripper's name.")
    type = property(lambda self: self._gripper.type, doc='"parallel_jaw" or "multi_finger".')
    source = property(lambda self: self._gripper.source, doc="The name or file given.")
    grip_force = property(lambda self: self._gripper.grip_force,
                          doc="N, total grip normal force (0 = not configured).")
    max_span = property(lambda self: self._gripper.max_span,
                        doc="m, the widest the open gripper spans.")
    yaml = property(lambda self: self._gripper.yaml, doc="The gripper as YAML (every key).")

    def __repr__(self):
        return f"grasp.Gripper({self.name!r}, {self.type})"


class Contacts:
    """A grasp's contacts: ``positions``, ``normals`` (inward) and ``tangents``, (K, 3) each,
    in O; ``patches`` (K,) the pad patch of each (-1 a point contact) and ``shares`` (K,) its
    share of the patch's normal force (docs/contact-model.md), both None when every contact is a
    point."""

    __slots__ = ("positions", "normals", "tangents", "links", "patches", "shares")

    def __init__(self, contacts):
        self.positions = _rows([c["position"] for c in contacts], 3)
        self.normals = _rows([c["normal"] for c in contacts], 3)
        self.tangents = _rows([c["tangent"] for c in contacts], 3)
        if any("patch" in c for c in contacts):
            self.patches = np.array([c.get("patch", -1) for c in contacts], dtype=np.int64)
            self.shares = np.array([c.get("share", 0.0) for c in contacts], dtype=np.float64)
        else:
            self.patches = self.shares = None
        # the link each contact belongs to (URDF grippers), else None
        self.links = [c["link"] for c in contacts] if all("link" in c for c in contacts) and \
            contacts else None

    def __len__(self):
        return len(self.positions)


class PlannedGrasp:
    """A grasp of ``grasp plan``: rank (0 = best), score, ``pose`` (4, 4) X_OG (the gripper
    frame G in O), ``position`` (3,), ``quaternion_wxyz`` (4,) with w >= 0, width (m between
    the contacts across the jaw), opening (the jaw's opening, None for hands), approach (z_G
    in O), draw (the sampler draw), fingertips ((T, 3) in G, hands), contacts (Contacts, as
    ``grasp eval --contacts`` reads them) and metrics (an EvalResult without surface). URDF
    grippers also have ``joints`` and ``open_joints`` (dicts: every non-fixed joint's value by
    its URDF name, at the grasp and before closing), ``root_pose`` (4, 4) X_O of the root link
    and ``pregrasp_pose`` (4, 4) X_OG at the standoff; these are None for the other grippers.
    ``robust`` is the dict of robust scores (``samples``, ``touched``, ``force_closure``,
    ``min_radius``, ``epsilon``, ``min_radius_mean``, ``epsilon_mean``) when the plan had
    ``robust_samples`` > 0, else None. ``status`` is the grasp's verdict in a pose document
    (``evaluate_poses``: "ok", "not_force_closure", ...), None in a plan."""

    def __init__(self, fields):
        self._fields = fields
        pose = fields["pose"]
        self.rank = fields["rank"]
        self.score = _number(fields["score"])
        self.pose = _rows(pose["matrix"], 4)
        self.position = _vector(pose["position"])
        self.quaternion_wxyz = _vector(pose["quaternion_wxyz"])
        self.width = _number(fields["width"])
        self.opening = fields["opening"]
        self.approach = _vector(fields["approach"])
        self.draw = fields["draw"]
        self.fingertips = _rows(fields["fingertips"], 3)
        self.contacts = Contacts(fields["contacts"])
        self.metrics = EvalResult(fields["metrics"])
        self.joints = dict(fields["joints"]) if "joints" in fields else None
        self.open_joints = dict(fields["open_joints"]) if "open_joints" in fields else None
        self.root_pose = _rows(fields["root_pose"], 4) if "root_pose" in fields else None
        self.pregrasp_pose = (_rows(fields["pregrasp_pose"], 4)
                              if "pregrasp_pose" in fields else None)
        self.robust = dict(fields["robust"]) if fields.get("robust") else None
        self.status = fields.get("status")

    def as_dict(self):
        """The grasp exactly as ``grasp plan`` writes it (JSON values)."""
        return dict(self._fields)

    def __repr__(self):
        return f"grasp.PlannedGrasp(rank={self.rank}, score={self.score!r}, width={self.width!r})"


class Scene:
    """A scene file (``grasp plan --scene``; docs/formats/scene.md): the object placed in the
    scene frame W, the obstacles around it and an optional support plane. ``Scene.load(path)``
    reads and checks it as the command does (ValueError naming the field of a bad file).

    ``path``, ``frame`` (the scene frame's name), ``X_WO`` (4, 4), ``object_mesh`` (the object's
    mesh file, resolved against the scene's folder), ``object_units`` ("m", "cm", "mm" or None),
    ``obstacles`` (dicts: ``kind`` "mesh", "box", "cylinder" or "sphere", ``X_WB`` (4, 4), and
    ``mesh`` for a mesh) and ``support`` ((4,) [nx, ny, nz, d] in W, or None). ``mesh()`` loads
    the object. ``plan(scene=...)`` plans in the scene."""

    __slots__ = ("_fields",)

    def __init__(self, fields):
        self._fields = fields

    @classmethod
    def load(cls, path):
        """Reads the scene file ``path``."""
        return cls(_grasp.read_scene(_path(path, "path")))

    @property
    def path(self):
        return self._fields["file"]

    @property
    def frame(self):
        return self._fields["frame"]

    @property
    def X_WO(self):
        return _rows(self._fields["X_WO"], 4)

    @property
    def object_mesh(self):
        return self._fields["object_mesh"]

    @property
    def object_units(self):
        return self._fields["object_units"]

    @property
    def obstacles(self):
        return [dict(o, X_WB=_rows(o["X_WB"], 4)) for o in self._fields["obstacles"]]

    @property
    def support(self):
        support = self._fields["support"]
        return None if support is None else _vector(support)

    def mesh(self):
        """The object's Mesh, in the scene's units."""
        return Mesh.load(self.object_mesh, units=self.object_units or "auto")

    def __repr__(self):
        return (f"grasp.Scene({self.path!r}, {len(self._fields['obstacles'])} obstacles, "
                f"support={self._fields['support'] is not None})")


class Plan:
    """The result of ``plan``: ``grasps`` (PlannedGrasps by rank), ``stats`` (the ``stats``
    block: counters, rejections, seconds), ``params`` (every value used) and ``document`` (the
    whole ``grasp plan`` document as a dict). Iterating a Plan iterates its grasps. A pose
    document (``evaluate_poses``) also has ``rejected``: the poses that did not close or
    collide, dicts {rank, status, pose}; empty for a plan."""

    def __init__(self, document):
        self.document = document
        self.rejected = [dict(r, pose=_rows(r["pose"]["matrix"], 4))
                         for r in document.get("rejected_poses", [])]
        self.grasps = [PlannedGrasp(g) for g in document["grasps"]]
        self.stats = document["stats"]
        self.params = document["params"]

    def __iter__(self):
        return iter(self.grasps)

    def __len__(self):
        return len(self.grasps)

    def report(self, path, *, top=10):
        """Writes ``grasp report --plan``'s pages of this plan into the folder ``path``
        (``index.html`` and the object's page, self-contained: three.js is embedded). The
        object's mesh is read again from ``document["object"]["mesh"]["path"]``. Returns the
        index page's path."""
        path = _path(path, "path")
        _grasp.write_report([json.dumps(self.document)], path,
                            _integer(top, "top", 1, 2**31 - 1))
        return os.path.join(path, "index.html")

    def __getitem__(self, index):
        return self.grasps[index]

    def __repr__(self):
        return f"grasp.Plan({len(self.grasps)} grasps)"


def plan(mesh=None, gripper="panda", *, samples=500, top=20, score="min_radius", seed=0,
         threads=0, prune=True, scene=None, **options):
    """Plans grasps of a mesh as ``grasp plan`` does: samples candidates, rejects colliding
    gripper poses, scores the rest by disturbance-force rejection, keeps the best ``top``
    distinct ones. The same seed gives the same grasps as ``grasp plan --seed`` for any
    ``threads``.

    ``mesh`` is a Mesh (lengths in meters; give ``units`` to Mesh.load otherwise) or a path,
    ``gripper`` a Gripper or what Gripper.load takes. Further keywords are ``grasp plan``'s
    options with '_' for '-' (``mu=0.5``, ``gravity=(0, 0, -0.1)``, ``sampler="antipodal"``,
    ``table=(0, 0, 1, 0)``, ...). ``prune=False`` is ``grasp plan --no-prune``: every
    collision-free candidate is evaluated (the same grasps; only the search's counters
    differ). ``scene`` (a Scene or a scene file's path) is ``grasp plan --scene``: the object is
    the scene's (give no ``mesh``), every gripper configuration is checked against its
    obstacles and support, and the document adds the ``scene`` block and each grasp's ``X_WG``
    and ``clearance``. Runs with the GIL released. Returns a Plan. Raises ValueError with the
    command's message (an unknown option lists the allowed ones).
    """
    scene_path = ""
    if scene is not None:
        if not isinstance(scene, Scene):
            scene = Scene.load(scene)
        if mesh is not None:
            raise ValueError("plan: mesh and a scene's object are both given: the scene names "
                             "the mesh")
        mesh = scene.mesh()
        scene_path = scene.path
    mesh = _mesh_of(mesh)
    gripper = _gripper_of(gripper)
    document, messages = _grasp.plan(
        mesh._mesh, gripper._gripper,
        _options(samples=samples, top=top, score=score, seed=seed, threads=threads, **options),
        _flag(prune, "prune"), scene_path)
    _emit(messages)
    return Plan(document)


def evaluate_poses(mesh, gripper="panda", poses=None, *, frame=None, threads=0, **options):
    """Scores given gripper poses (another planner's grasps, a dataset's) as ``grasp eval
    --poses`` does: each pose is closed onto the object as the planner closes its own, checked
    for collision and, when free, evaluated in full.

    ``poses`` is an array (N, 4, 4) or (4, 4) of X_OG, or the path of a poses file (JSON, an
    ACRONYM HDF5, a .npy). ``frame`` is "grasp" (our gripper frame G) or "acronym" (ACRONYM's
    hand frame H); None takes "grasp" for arrays and the file format's own for files. Further
    keywords are ``grasp plan``'s options (``mu=0.5``, ``mass=0.3``, ...). Returns a Plan
    whose grasps are the poses that closed without collision, in the given order (rank = the
    pose's index, each with its ``status``), and whose ``rejected`` lists the others. Raises
    ValueError with the command's message.
    """
    mesh = _mesh_of(mesh)
    gripper = _gripper_of(gripper)
    if frame is not None:
        frame = _text(frame, "frame")
    if isinstance(poses, (str, os.PathLike)):
        path, array = _path(poses, "poses"), np.zeros((0, 4, 4))
    else:
        if poses is None:
            raise ValueError("poses: give an array (N, 4, 4) or a poses file")
        try:
            array = np.asarray(poses, dtype=np.float64)
        except (TypeError, ValueError) as error:
            raise ValueError(f"poses must be numbers of shape (N, 4, 4): {error}") from None
        if array.shape == (4, 4):
            array = array[np.newaxis]
        if array.ndim != 3 or array.shape[1:] != (4, 4) or array.shape[0] == 0:
            raise ValueError(f"poses must have the shape (N, 4, 4) with N >= 1, got "
                             f"{array.shape}")
        path = ""
    document, messages = _grasp.evaluate_poses(
        mesh._mesh, gripper._gripper, array, path, frame or "",
        _options(threads=threads, **options))
    _emit(messages)
    return Plan(document)


_SCORE_COLUMNS = ("status", "force_closure", "min_radius_exact", "min_radius", "volume",
                  "epsilon", "gws_volume", "num_hyperplanes", "closed", "offset_resistible")


class Database:
    """A grasp database (``grasp db build``), opened read-only; the schema is README.md's
    "Database schema". Raises FileNotFoundError for a missing file, ValueError for a file that
    is not a grasp database."""

    def __init__(self, path):
        self.path = _path(path, "database")
        _grasp.db_runs(self.path)  # checks that it opens

    def report(self, path, *, run=None, object=None, top=10):
        """Writes ``grasp report --db``'s pages into the folder ``path``: a page per completed
        object of the run (``run``: its id, None for the only one) named ``object`` (None:
        all), the failed ones listed in the index. Returns the index page's path."""
        path = _path(path, "path")
        if run is not None and (isinstance(run, (bool, np.bool_)) or
                                not isinstance(run, numbers.Integral) or not 0 < run < 2**63):
            raise ValueError(f"run must be a run id (a positive integer) or None, got "
                             f"{_shown(run)}")
        if object is not None:
            object = _text(object, "object")
        _grasp.write_database_report(self.path, path, 0 if run is None else int(run),
                                     object or "", _integer(top, "top", 1, 2**31 - 1))
        return os.path.join(path, "index.html")

    def runs(self):
        """The runs by id: id, config_hash, config (every parameter), version, seed, gripper
        {name, type, yaml}, created, objects_done, objects_failed, grasps."""
        return _grasp.db_runs(self.path)

    def results(self, object=None, run=None, top=0, min_score=None, include_failed=True):
        """The stored results by object name and run: run, object {name, path, content_hash,
        num_vertices, num_faces, volume, bbox_min, bbox_max}, status, reason, seconds,
        finished and grasps (at most ``top`` per object, 0 = all, scoring at least
        ``min_score``), each with its columns, ``grasp``, the grasp as ``grasp plan`` wrote
        it, and ``validation``, its simulation by ``grasp validate --db`` (None if none)."""
        if run is not None and (isinstance(run, (bool, np.bool_)) or
                                not isinstance(run, numbers.Integral) or
                                not -2**63 <= run < 2**63):
            raise ValueError(f"run must be a run id (an integer) or None, got {_shown(run)}")
        if object is not None and not isinstance(object, str):
            raise ValueError(f"object must be an object name (a str) or None, got "
                             f"{_shown(object)}")
        return _grasp.db_results(self.path, object, None if run is None else int(run),
                                 _integer(top, "top (0: all)", 0, 2**31 - 1),
                                 None if min_score is None else _real(min_score, "min_score"),
                                 _flag(include_failed, "include_failed"))

    def objects(self):
        """The objects with a stored result (done or failed), one dict each as in results()."""
        seen, out = set(), []
        for r in self.results(top=1):
            key = (r["object"]["name"], r["object"]["content_hash"])
            if key not in seen:
                seen.add(key)
                out.append(r["object"])
        return out

    def grasps(self, object=None, run=None, top=0, min_score=None):
        """The stored grasps of completed objects as columns of numpy arrays (N rows): object
        (str), run, rank, draw, num_contacts (int64), score, width (float64), position (N, 3),
        quaternion_wxyz (N, 4), approach (N, 3), pose (N, 4, 4) X_OG, and the score columns
        status (str), force_closure, closed, offset_resistible (bool), min_radius_exact,
        min_radius, volume, epsilon, gws_volume (float64), num_hyperplanes (int64), and the
        validations as the ACRONYM export writes them: object_in_gripper (int8: 1 held, 0 not,
        -1 not simulated) and breaking_force (float64 N: inf no slip up to the push limit, NaN
        no push ran)."""
        rows = [(r, g) for r in self.results(object, run, top, min_score, False)
                for g in r["grasps"]]
        out = {
            "object": np.array([r["object"]["name"] for r, _ in rows], dtype=str),
            "run": np.array([r["run"] for r, _ in rows], dtype=np.int64),
        }
        for key in ("rank", "draw", "num_contacts"):
            out[key] = np.array([g[key] for _, g in rows], dtype=np.int64)
        for key in ("score", "width"):
            out[key] = np.array([_number(g[key]) for _, g in rows], dtype=np.float64)
        out["position"] = _rows([g["position"] for _, g in rows], 3)
        out["quaternion_wxyz"] = _rows([g["quaternion_wxyz"] for _, g in rows], 4)
        out["approach"] = _rows([g["approach"] for _, g in rows], 3)
        out["pose"] = np.array([g["grasp"]["pose"]["matrix"] for _, g in rows],
                               dtype=np.float64).reshape(len(rows), 4, 4)
        for key in _SCORE_COLUMNS:
            values = [g["scores"][key] for _, g in rows]
            if key == "status":
                out[key] = np.array(values, dtype=str)
            elif key in ("force_closure", "closed", "offset_resistible"):
                out[key] = np.array(values, dtype=bool)
            elif key == "num_hyperplanes":
                out[key] = np.array(values, dtype=np.int64)
            else:
                out[key] = np.array([_number(v) for v in values], dtype=np.float64)
        held, breaking = [], []
        for _, g in rows:
            v = g["validation"]
            held.append(-1 if v is None else int(v["hold_success"]))
            if v is None or v["status"] != "ok":
                breaking.append(np.nan)
            else:
                breaking.append(np.inf if v["breaking_force"] is None else v["breaking_force"])
        out["object_in_gripper"] = np.array(held, dtype=np.int8)
        out["breaking_force"] = np.array(breaking, dtype=np.float64)
        return out

    def __repr__(self):
        return f"grasp.Database({self.path!r})"


def build_database(meshes, db, gripper="panda", *, config=None, ext="obj,stl,ply,off",
                   shard=None, resume=True, retry_failed=False, require_closed=False, jobs=1,
                   **options):
    """Plans every object of a directory or list file into a grasp database, as ``grasp db
    build`` does (the same call): one transaction per object, every object with the same seed
    (its grasps equal ``plan``'s with the same options), the database created if missing.

    ``meshes`` is a directory searched recursively for the extensions ``ext``, or a list file
    of mesh paths; object names are the paths relative to it, without extension. ``gripper``
    is a built-in name or a gripper YAML file, ``config`` a planning config (YAML) whose keys
    the keywords override. ``shard="I/N"`` plans only the objects whose content hash is I
    modulo N; ``resume`` skips the objects already complete for the same config (done, or
    failed unless ``retry_failed``), ``resume=False`` plans every object again, replacing its
    stored result; ``require_closed`` records open meshes as failed; ``jobs`` objects are
    planned at once, sharing ``threads``. Further keywords are ``grasp db build``'s planning
    options with '_' for '-' (``samples=200``, ``top=5``, ``seed=3``, ``threads=2``,
    ``units="mm"``, ...).

    Runs with the GIL released; Ctrl-C drops the objects in flight (never a saved one) and
    raises KeyboardInterrupt: call again to resume. Returns the counts: run (id), config_hash,
    objects (of the shard), skipped, planned (objects - skipped), done, failed,
    planned_elsewhere (left to another build on the same database), not_planned, grasps
    (written), seconds. Raises ValueError with the command's message for bad input
    (FileNotFoundError for missing meshes). Read the result with Database.
    """
    return _grasp.build_database(
        _path(meshes, "meshes"), _path(db, "db"),
        "" if config is None else _path(config, "config"),
        _options(gripper=gripper, **options),
        _options(ext=ext, shard=shard, resume=resume, retry_failed=retry_failed,
                 require_closed=require_closed, jobs=jobs))
