# Type stubs of the grasp package (docstrings are in __init__.py).
import os
from typing import Any, Dict, Iterable, Iterator, List, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str

_Path = Union[str, os.PathLike]
_Vec3 = Union[Sequence[float], npt.NDArray[np.float64]]
_Array = npt.ArrayLike
_GraspSpec = Union[Tuple[_Array, _Array], Tuple[_Array, _Array, Optional[_Array]],
                   Dict[str, Any], "Contacts", "PlannedGrasp"]

class GraspWarning(UserWarning): ...

class Mesh:
    def __init__(self, vertices: Any, faces: Optional[_Array] = ..., *, name: str = ...) -> None: ...
    @classmethod
    def load(cls, path: _Path, *, units: str = ...) -> "Mesh": ...
    @property
    def vertices(self) -> npt.NDArray[np.float64]: ...
    @property
    def faces(self) -> npt.NDArray[np.int64]: ...
    @property
    def path(self) -> str: ...
    @property
    def info(self) -> Dict[str, Any]: ...
    @property
    def warnings(self) -> List[str]: ...
    @property
    def centroid(self) -> npt.NDArray[np.float64]: ...

class Surface:
    directions: npt.NDArray[np.float64]
    radius: npt.NDArray[np.float64]
    def points(self) -> npt.NDArray[np.float64]: ...

class EvalResult:
    name: Optional[str]
    status: str
    message: str
    num_contacts: int
    force_closure: bool
    offset_resistible: bool
    num_hyperplanes: int
    epsilon: float
    torque_scale: float
    gws_volume: float
    min_radius: float
    min_radius_exact: float
    worst_direction: Optional[npt.NDArray[np.float64]]
    worst_vertex: Optional[int]
    closed: bool
    volume: float
    volume_method: str
    num_directions: int
    num_vertices: int
    centroid: npt.NDArray[np.float64]
    surface: Optional[Surface]
    params: Dict[str, Any]
    def as_dict(self) -> Dict[str, Any]: ...

def evaluate(mesh: Union[Mesh, _Path], positions: _Array, normals: _Array,
             tangents: Optional[_Array] = ..., *, mu: float = ..., edges: int = ...,
             mu_disturbance: float = ..., gravity: _Vec3 = ...,
             offset_wrench: Optional[Sequence[float]] = ..., directions: str = ...,
             task_region: str = ..., algorithm: str = ..., buckets: Optional[int] = ...,
             contact_tolerance: float = ..., strict: bool = ...) -> EvalResult: ...

def evaluate_many(mesh: Union[Mesh, _Path], grasps: Iterable[_GraspSpec], *, mu: float = ...,
                  edges: int = ..., mu_disturbance: float = ..., gravity: _Vec3 = ...,
                  offset_wrench: Optional[Sequence[float]] = ..., directions: str = ...,
                  task_region: str = ..., algorithm: str = ..., buckets: Optional[int] = ...,
                  threads: int = ..., contact_tolerance: float = ...,
                  strict: bool = ...) -> List[EvalResult]: ...

class Gripper:
    @classmethod
    def load(cls, name_or_yaml: _Path) -> "Gripper": ...
    @staticmethod
    def builtin() -> List[str]: ...
    @property
    def name(self) -> str: ...
    @property
    def type(self) -> str: ...
    @property
    def source(self) -> str: ...
    @property
    def grip_force(self) -> float: ...
    @property
    def max_span(self) -> float: ...
    @property
    def yaml(self) -> str: ...

class Contacts:
    positions: npt.NDArray[np.float64]
    normals: npt.NDArray[np.float64]
    tangents: npt.NDArray[np.float64]
    links: Optional[List[str]]
    def __len__(self) -> int: ...

class PlannedGrasp:
    rank: int
    score: float
    pose: npt.NDArray[np.float64]
    position: npt.NDArray[np.float64]
    quaternion_wxyz: npt.NDArray[np.float64]
    width: float
    opening: Optional[float]
    approach: npt.NDArray[np.float64]
    draw: int
    fingertips: npt.NDArray[np.float64]
    contacts: Contacts
    metrics: EvalResult
    joints: Optional[Dict[str, float]]
    open_joints: Optional[Dict[str, float]]
    root_pose: Optional[npt.NDArray[np.float64]]
    pregrasp_pose: Optional[npt.NDArray[np.float64]]
    robust: Optional[Dict[str, Any]]
    status: Optional[str]
    def as_dict(self) -> Dict[str, Any]: ...

class Plan:
    grasps: List[PlannedGrasp]
    stats: Dict[str, Any]
    params: Dict[str, Any]
    document: Dict[str, Any]
    rejected: List[Dict[str, Any]]
    def __iter__(self) -> Iterator[PlannedGrasp]: ...
    def __len__(self) -> int: ...
    def __getitem__(self, index: int) -> PlannedGrasp: ...
    def report(self, path: _Path, *, top: int = ...) -> str: ...

class Scene:
    @classmethod
    def load(cls, path: _Path) -> "Scene": ...
    @property
    def path(self) -> str: ...
    @property
    def frame(self) -> str: ...
    @property
    def X_WO(self) -> npt.NDArray[np.float64]: ...
    @property
    def object_mesh(self) -> str: ...
    @property
    def object_units(self) -> Optional[str]: ...
    @property
    def obstacles(self) -> List[Dict[str, Any]]: ...
    @property
    def support(self) -> Optional[npt.NDArray[np.float64]]: ...
    def mesh(self) -> Mesh: ...

def plan(mesh: Optional[Union[Mesh, _Path]] = ..., gripper: Union[Gripper, _Path] = ..., *,
         samples: int = ..., top: int = ..., score: str = ..., seed: int = ...,
         threads: int = ..., prune: bool = ..., scene: Optional[Union[Scene, _Path]] = ...,
         **options: Any) -> Plan: ...

def evaluate_poses(mesh: Union[Mesh, _Path], gripper: Union[Gripper, _Path] = ...,
                   poses: Union[npt.ArrayLike, _Path, None] = ..., *, frame: Optional[str] = ...,
                   threads: int = ..., **options: Any) -> Plan: ...

class Database:
    path: str
    def __init__(self, path: _Path) -> None: ...
    def report(self, path: _Path, *, run: Optional[int] = ..., object: Optional[str] = ...,
               top: int = ...) -> str: ...
    def runs(self) -> List[Dict[str, Any]]: ...
    def results(self, object: Optional[str] = ..., run: Optional[int] = ..., top: int = ...,
                min_score: Optional[float] = ...,
                include_failed: bool = ...) -> List[Dict[str, Any]]: ...
    def objects(self) -> List[Dict[str, Any]]: ...
    def grasps(self, object: Optional[str] = ..., run: Optional[int] = ..., top: int = ...,
               min_score: Optional[float] = ...) -> Dict[str, np.ndarray]: ...

def build_database(meshes: _Path, db: _Path, gripper: _Path = ..., *,
                   config: Optional[_Path] = ..., ext: str = ..., shard: Optional[str] = ...,
                   resume: bool = ..., retry_failed: bool = ..., require_closed: bool = ...,
                   jobs: int = ..., **options: Any) -> Dict[str, Any]: ...
