# Type stubs of the cndt_octomap package (the compiled _core and the
# generators of __init__.py), so that editors complete and type-check it.
from typing import Iterator, List, Optional, Tuple, overload

import numpy as np
import numpy.typing as npt

__version__: str

ArrayLike = npt.ArrayLike
Points = npt.NDArray[np.float32]          # (N, 3)
Labels = npt.NDArray[np.uint32]           # (N,)
Matrix4 = npt.NDArray[np.float64]         # (4, 4)
Vector3 = npt.NDArray[np.float64]         # (3,)
ScanTuple = Tuple[Points, Optional[Labels], Matrix4]

KEPT: int
REMOVED: int
UNKNOWN: int

# ---- errors -------------------------------------------------------------------
class Error(RuntimeError):
    """Base of every error the library raises on purpose (cndt::Error)."""
class FileError(Error):
    """A file could not be opened, written, flushed or renamed into place."""
    path: str
class InputError(Error):
    """Input data is malformed; the message names the file and the problem."""
    path: str
    problem: str
class MapFormatError(Error):
    """A map file is truncated, corrupt, of another tree type or an unknown format version."""

# ---- settings -------------------------------------------------------------------
class UpdateMode:
    OctoMap: UpdateMode
    NdtOm: UpdateMode
    ClusteredNdtOm: UpdateMode
    name: str
    value: int
    def __init__(self, value: int) -> None: ...
    def __int__(self) -> int: ...

class MembershipTest:
    BetaBinomial: MembershipTest
    PearsonPValue: MembershipTest
    ChiSquareDensity: MembershipTest
    name: str
    value: int
    def __init__(self, value: int) -> None: ...

def update_mode_from_string(name: str) -> UpdateMode: ...
def membership_test_from_string(name: str) -> MembershipTest: ...
@overload
def to_string(mode: UpdateMode) -> str: ...
@overload
def to_string(test: MembershipTest) -> str: ...
def default_clusterable_classes() -> List[int]: ...

class NdtSensorModel:
    """NDT-OM sensor model and range limits (cndt::NdtSensorModel); the defaults drop no point."""
    eta: float
    prob_hit: float
    prob_miss: float
    sensor_noise_m: float
    clamp_max_log_odds: float
    clamp_min_log_odds: float
    max_point_count: float
    min_points_for_gaussian: int
    eigenvalue_ratio: float
    min_range_m: float
    max_range_m: float
    decisive_likelihood: float
    decisive_needs_free_evidence: bool
    judge_new_cells_by_scan_gaussian: bool
    min_pass_probability: float
    def __init__(self) -> None: ...
    @staticmethod
    def kitti() -> NdtSensorModel:
        """The defaults with the paper's KITTI range limits (2.5-120 m): what `cndt map` starts from."""
    @staticmethod
    def paper() -> NdtSensorModel: ...
    @staticmethod
    def cleaning() -> NdtSensorModel:
        """kitti() with p_miss 0.49 and a free clamp of -30 (`cndt clean`, `cndt map --cleaning`)."""
    def validate(self) -> None: ...

class ClusteringSettings:
    """Settings of the C-NDT-OM clustering (cndt::ClusteringSettings)."""
    enabled: bool
    clusterable_classes: List[int]
    instance_aware: bool
    w_own: float
    w_cluster: float
    membership_test: MembershipTest
    membership_prior: float
    leave_threshold: float
    evidence_decay: float
    share_decisive_only: bool
    keep_ghosts: bool
    eject_new_occupant: bool
    def __init__(self) -> None: ...
    def is_clusterable(self, class_id: int) -> bool: ...
    def validate(self) -> None: ...

class ClassifySettings:
    """How points are kept or removed by the final map; `cndt clean` uses recommended()."""
    max_mahalanobis: float
    noise_floor_m: float
    threads: int
    def __init__(self) -> None: ...
    @staticmethod
    def recommended() -> ClassifySettings: ...

class ScanUpdateStats:
    points_in: int
    points_used: int
    points_skipped: int
    local_cells: int
    traversed_cells: int
    updated_cells: int
    clusters_touched: int
    cluster_cells_updated: int
    seconds_local_grid: float
    seconds_rays: float
    seconds_gather: float
    seconds_clusters: float
    seconds_apply: float
    seconds_total: float

# ---- the map --------------------------------------------------------------------------
class Cell:
    """A cell found by ClusteredNdtOcTree.search()."""
    centre: Vector3
    log_odds: float
    occupancy: float
    occupied: bool
    has_payload: bool
    has_gaussian: bool
    label: int
    label_class: int
    instance: int
    cluster_id: int
    membership: float
    point_count: float
    hits: float
    passes: float
    mean: Vector3
    covariance: npt.NDArray[np.float64]

class ClusteredNdtOcTree:
    """The Clustered NDT Occupancy Map (cndt::ClusteredNdtOcTree)."""
    update_mode: UpdateMode
    sensor_model: NdtSensorModel
    clustering_settings: ClusteringSettings
    thread_count: int
    octomap_prob_hit: float
    octomap_prob_miss: float
    octomap_occupancy_threshold: float
    octomap_clamping_min: float
    octomap_clamping_max: float
    @property
    def resolution(self) -> float: ...
    @property
    def tree_type(self) -> str: ...
    @property
    def scan_count(self) -> int: ...
    def __init__(self, resolution: float) -> None: ...
    @staticmethod
    def from_file(path: str) -> ClusteredNdtOcTree:
        """A native .ot, an OctoMap .bt or an octomap::OcTree .ot; FileError or MapFormatError."""
    @staticmethod
    def from_bytes(data: bytes) -> ClusteredNdtOcTree: ...
    def write(self, path: str) -> None:
        """The native .ot, crash-safely; FileError."""
    def to_bytes(self) -> bytes: ...
    def write_binary(self, path: str) -> None: ...
    def write_binary_const(self, path: str) -> None: ...
    def read_binary(self, path: str) -> None: ...
    def set_update_mode(self, mode: UpdateMode) -> None: ...
    def set_sensor_model(self, model: NdtSensorModel) -> None: ...
    def set_clustering_settings(self, settings: ClusteringSettings) -> None: ...
    def set_thread_count(self, threads: int) -> None: ...
    def insert_point_cloud(self, points: ArrayLike, origin: ArrayLike, labels: Optional[ArrayLike] = None,
                           max_range: float = -1.0) -> None:
        """One scan: points (N, 3) world frame, sensor origin (3,), labels (N,) uint32 or None.
        The GIL is released while the map updates."""
    def last_scan_stats(self) -> ScanUpdateStats: ...
    def memory_usage(self) -> int: ...
    def size(self) -> int: ...
    def num_leaf_nodes(self) -> int: ...
    def payload_cell_count(self) -> int: ...
    def cluster_count(self) -> int: ...
    def largest_cluster_size(self) -> int: ...
    def bounding_box(self) -> Tuple[Vector3, Vector3]: ...
    def clear(self) -> None: ...
    def occupied_cells(self) -> np.ndarray:
        """Structured array: centre, size, mean, covariance, label, cluster_id, membership, occupancy,
        point_count, has_gaussian."""
    def search(self, xyz: ArrayLike) -> Optional[Cell]: ...
    def classify_points(self, points: ArrayLike, settings: ClassifySettings = ...) -> npt.NDArray[np.uint8]:
        """KEPT (1), REMOVED (0) or UNKNOWN (2, no cell holds the point) per point; kept is `cndt clean`'s
        decision (with ClassifySettings.recommended())."""
    def __eq__(self, other: object) -> bool: ...
    def __copy__(self) -> ClusteredNdtOcTree: ...

# ---- readers ----------------------------------------------------------------------------
class Scan:
    points: Points
    labels: Optional[Labels]
    origin: Vector3
    pose: Matrix4
    source: str
    index: int
    skipped_nonfinite: int
    mask: Optional[npt.NDArray[np.uint8]]
    def __len__(self) -> int: ...

class ScanSource:
    def __len__(self) -> int: ...
    def size(self) -> int: ...
    def read(self, i: int) -> Scan: ...
    def __getitem__(self, i: int) -> Scan: ...
    def has_labels(self) -> bool: ...
    def describe(self) -> str: ...

class KittiSequence(ScanSource):
    def __init__(self, folder: str, use_labels: bool = True, pose: str = "source", mask_folder: str = "") -> None: ...
    def lidar_pose(self, i: int) -> Matrix4: ...

class PcdSource(ScanSource):
    def __init__(self, path: str, use_labels: bool = True, pose: str = "source") -> None: ...

def open_scan_source(path: str, use_labels: bool = True, pose: str = "source") -> ScanSource: ...
def read_kitti_bin(path: str) -> npt.NDArray[np.float32]: ...
def read_kitti_labels(path: str, expected_count: int = -1) -> Labels: ...
def read_kitti_poses(path: str) -> npt.NDArray[np.float64]: ...
def read_point_cloud_pcd(path: str) -> Tuple[Points, Optional[Labels], Matrix4]: ...
def write_point_cloud_pcd(path: str, points: ArrayLike, labels: Optional[ArrayLike] = None) -> None: ...

def read_kitti_sequence(folder: str, use_labels: bool = True, pose: str = "source", start: int = 0,
                        stop: Optional[int] = None) -> Iterator[ScanTuple]: ...
def read_pcd(path: str, use_labels: bool = True, pose: str = "source", start: int = 0,
             stop: Optional[int] = None) -> Iterator[ScanTuple]: ...
def read_scans(path: str, use_labels: bool = True, pose: str = "source", start: int = 0,
               stop: Optional[int] = None) -> Iterator[ScanTuple]: ...

# ---- simulator -----------------------------------------------------------------------------
class Scenario:
    preset: str
    seed: int
    traversal_count: int
    def sequence(self, traversal: int) -> str: ...
    def scan_count(self, traversal: int) -> int: ...
    def ground_truth_poses(self, traversal: int) -> List[Matrix4]: ...

class SimulatedScan:
    points: Points
    labels: Labels
    intensity: npt.NDArray[np.float32]
    pose: Matrix4
    origin: Vector3
    time_s: float
    def __len__(self) -> int: ...

def scenario_presets() -> List[str]: ...
def make_scenario(preset: str, seed: int = 1, scans_per_traversal: int = 0) -> Scenario: ...
def simulate_scan(scenario: Scenario, traversal: int, scan: int) -> SimulatedScan: ...
def write_scenario(scenario: Scenario, out_dir: str) -> None: ...
def simulate_sequence(scenario: Scenario, traversal: int = 0, start: int = 0,
                      stop: Optional[int] = None) -> Iterator[ScanTuple]: ...
def simulate_preset(preset: str, seed: int = 1, traversal: int = 0,
                    scans_per_traversal: int = 0) -> Iterator[ScanTuple]: ...

# ---- pose refinement ----------------------------------------------------------------------------
class ScanMatchSettings:
    voxel_m: float
    min_range_m: float
    max_range_m: float
    coarse_inflation_m: float
    fine_inflation_m: float
    levels: int
    iterations_per_level: int
    tolerance_m: float
    tolerance_rad: float
    max_step_m: float
    max_step_rad: float
    min_matched_centroids: int
    threads: int
    def __init__(self) -> None: ...
    def validate(self) -> None: ...
    @staticmethod
    def for_map(map: ClusteredNdtOcTree) -> ScanMatchSettings: ...

class ScanMatchResult:
    correction: Matrix4
    accepted: bool
    centroids: int
    matched_centroids: int
    iterations: int
    step_m: float
    step_rad: float
    score: float

class PoseRefiner:
    correction: Matrix4
    def __init__(self, settings: ScanMatchSettings = ...) -> None: ...
    def refine(self, map: ClusteredNdtOcTree, points: ArrayLike, origin: ArrayLike,
               pose: ArrayLike) -> Tuple[Points, Vector3, Matrix4, ScanMatchResult]: ...
    def scans_refined(self) -> int: ...
    def scans_rejected(self) -> int: ...

# ---- exports (`cndt export`) ----------------------------------------------------------------------
def write_cells_pcd(tree: ClusteredNdtOcTree, path: str, ascii: bool = False) -> None: ...
def write_cells_ply(tree: ClusteredNdtOcTree, path: str, ascii: bool = False) -> None: ...
def write_color_octree(tree: ClusteredNdtOcTree, path: str, coloring: str = "label",
                       include_free: bool = False) -> None: ...

# ---- 2D occupancy grid (`cndt export MAP.ot -o MAP.pgm`) ------------------------------------------
class EmptyGridError(Error):
    """Nothing of the map lies in the height band: there is nothing to draw."""

class GridCellState:
    Unknown: GridCellState
    Free: GridCellState
    Occupied: GridCellState
    name: str
    value: int
    def __init__(self, value: int) -> None: ...
    def __int__(self) -> int: ...

class GridProjectionSettings:
    """The height band (None: from the ground estimate) and the occupancy thresholds (None: the map's)."""
    z_min: Optional[float]
    z_max: Optional[float]
    min_height_above_ground_m: float
    max_height_above_ground_m: float
    occupied_threshold: Optional[float]
    free_threshold: Optional[float]
    def __init__(self) -> None: ...

class OccupancyGrid2D:
    """One pixel per finest column; row 0 at the lowest y; origin: the corner of pixel (0, 0)."""
    width: int
    height: int
    resolution: float
    origin_x: float
    origin_y: float
    z_min: float
    z_max: float
    ground_z: Optional[float]
    occupied_threshold: float
    free_threshold: float
    cells: npt.NDArray[np.uint8]          # (height, width), GridCellState values, read-only view
    occupancy: npt.NDArray[np.float32]    # (height, width), NaN where unknown, read-only view
    def at(self, x: int, y: int) -> GridCellState: ...
    def pixel_of(self, x: float, y: float) -> Optional[Tuple[int, int]]: ...
    def count(self, state: GridCellState) -> int: ...

def estimate_ground_height(tree: ClusteredNdtOcTree) -> Optional[float]: ...
def project_to_grid(tree: ClusteredNdtOcTree, settings: GridProjectionSettings = ...) -> OccupancyGrid2D: ...
def write_map_server_map(grid: OccupancyGrid2D, pgm_path: str) -> None: ...
def map_server_yaml_path(pgm_path: str) -> str: ...
