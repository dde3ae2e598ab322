"""Reading a finished OpenFOAM run: written times, the fields through VTK's OpenFOAM
reader (pyvista), the probe history.
"""

from __future__ import annotations

import contextlib
import math
import os
import re
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from postprocessing.errors import CorruptInputError, MissingInputError, RunDirectoryError

if TYPE_CHECKING:
    import pyvista as pv

_NUMBER = re.compile(r"[-+]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][-+]?[0-9]+)?")
_TIME_NAME = re.compile(r"^[0-9]+(\.[0-9]*)?([eE][+-]?[0-9]+)?$")


def solution_times(case_dir: Path) -> list[str]:
    """Written times after 0 that hold ``U``, reconstructed or in ``processor0``, in order."""
    times: list[str] = []
    for root in (case_dir, case_dir / "processor0"):
        if root.is_dir():
            times = [
                p.name
                for p in root.iterdir()
                if _TIME_NAME.match(p.name) and float(p.name) > 0 and (p / "U").is_file()
            ]
        if times:
            break
    return sorted(times, key=float)


def _pick_time(case_dir: Path, time: float | str | None) -> str:
    times = solution_times(case_dir)
    if not times:
        raise RunDirectoryError(case_dir, "no written solution (a time directory after 0 with U)")
    if time is None:
        return times[-1]
    best = min(times, key=lambda name: abs(float(name) - float(time)))
    if not math.isclose(float(best), float(time), rel_tol=1e-9, abs_tol=1e-12):
        raise MissingInputError(case_dir / str(time), f"no written time {time}; have {times}")
    return best


def _is_wedge(mesh: pv.UnstructuredGrid) -> bool:
    """An axisymmetric wedge about the x axis: all points at y >= 0 within a narrow angle.

    (The patch groups that would say so are not always in the boundary file.)
    """
    pts = np.asarray(mesh.points)
    return bool(pts[:, 1].min() >= -1e-9 and _wedge_angle(mesh) < 45.0)


def _wedge_angle(mesh: pv.UnstructuredGrid) -> float:
    """Opening angle [deg] of a wedge mesh about the x axis, from its extreme points."""
    pts = np.asarray(mesh.points)
    angle = np.degrees(np.arctan2(pts[:, 2], pts[:, 1]))
    return float(angle.max() - angle.min())


class FoamFields:
    """The cell and interpolated point fields of one written time of a run.

    Opened with :func:`open_fields`. The case is read through a scratch directory of
    symbolic links, so nothing is written into the run directory.

    Attributes
    ----------
    mesh : pyvista.UnstructuredGrid
        The internal mesh with cell data and cell-to-point interpolated point data.
    time_name : str
    wedge : bool
        The mesh is an axisymmetric wedge: all points at y >= 0, within 45 deg about x.
    wedge_fraction : float
        The fraction of the full circle the mesh covers (1 unless ``wedge``).
    inlet_area : float
        Area of the ``inlet`` patch of the full circle [m2].
    """

    def __init__(
        self, mesh: pv.UnstructuredGrid, time_name: str, wedge: bool, inlet_area: float
    ) -> None:
        self.mesh = mesh
        self.time_name = time_name
        self.wedge = wedge
        self.wedge_fraction = _wedge_angle(mesh) / 360.0 if wedge else 1.0
        self.inlet_area = inlet_area / self.wedge_fraction

    def sample(self, points: np.ndarray, names: tuple[str, ...] = ("U", "p")) -> dict:
        """Linear interpolation of point fields at ``points`` (N x 3); NaN outside the mesh."""
        import pyvista as pv

        probe = pv.PolyData(np.asarray(points, dtype=float)).sample(self.mesh)
        valid = np.asarray(probe["vtkValidPointMask"]).astype(bool)
        out = {}
        for name in names:
            values = np.array(probe[name], dtype=float)
            values[~valid] = np.nan
            out[name] = values
        return out

    def cell_speed(self) -> tuple[np.ndarray, np.ndarray]:
        """Cell centres (N x 3) and |U| of every cell."""
        centres = np.asarray(self.mesh.cell_centers().points)
        speed = np.linalg.norm(np.asarray(self.mesh.cell_data["U"]), axis=1)
        return centres, speed


@contextlib.contextmanager
def open_fields(case_dir: str | Path, time: float | str | None = None) -> Iterator[FoamFields]:
    """Read the fields of one written time (default: the latest) of a run.

    Raises
    ------
    RunDirectoryError
        No written solution.
    MissingInputError
        The requested time was not written.
    CorruptInputError
        VTK's reader could not read the mesh, U or the inlet patch at that time.
    """
    import pyvista as pv

    case_dir = Path(case_dir).resolve()
    time_name = _pick_time(case_dir, time)
    with tempfile.TemporaryDirectory(prefix="air-foam-") as scratch:
        root = Path(scratch)
        for entry in case_dir.iterdir():
            if not entry.name.startswith("."):
                os.symlink(entry, root / entry.name)
        (root / "case.foam").touch()
        reader = pv.POpenFOAMReader(str(root / "case.foam"))
        if not (case_dir / time_name).is_dir():
            reader.case_type = "decomposed"
        reader.set_active_time_value(float(time_name))
        reader.disable_all_patch_arrays()
        reader.enable_patch_array("internalMesh")
        reader.enable_patch_array("patch/inlet")
        with pv.VtkErrorCatcher(send_to_logging=False) as caught:
            blocks = reader.read()
        names = blocks.keys()  # MultiBlock's `in` tests blocks, not names
        mesh = blocks["internalMesh"] if "internalMesh" in names else None
        if caught.error_events or mesh is None or "U" not in mesh.point_data:
            raise CorruptInputError(
                case_dir / time_name / "U", "VTK's OpenFOAM reader could not read U"
            )
        boundary = blocks["boundary"] if "boundary" in names else None
        patches = boundary.keys() if boundary is not None else []
        inlet = boundary["inlet"] if "inlet" in patches else None
        if inlet is None or inlet.n_cells == 0:
            raise CorruptInputError(case_dir / "constant/polyMesh/boundary", "no inlet patch")
        area = float(inlet.compute_cell_sizes(length=False, volume=False)["Area"].sum())
        yield FoamFields(mesh, time_name, _is_wedge(mesh), area)


def probe_history(case_dir: str | Path) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Velocity history of the ``air_probes`` function object (cases/common/air).

    Returns
    -------
    times : (T,) array
        Increasing. A restart from t_r writes a new file ``<t_r>/U``; what earlier files
        recorded after t_r was superseded by it and is left out.
    locations : (P, 3) array
        The probe points.
    velocity : (T, P, 3) array
        U at each probe and time.

    Raises
    ------
    MissingInputError
        The run wrote no probe output.
    """
    files = sorted(
        Path(case_dir).glob("postProcessing/air_probes/*/U"), key=lambda p: float(p.parent.name)
    )
    if not files:
        raise MissingInputError(Path(case_dir) / "postProcessing/air_probes", "no probe output")
    locations: list[list[float]] = []
    times: list[float] = []
    rows: list[list[float]] = []
    for path in files:
        start = float(path.parent.name)
        kept = [i for i, t in enumerate(times) if t <= start]
        times = [times[i] for i in kept]
        rows = [rows[i] for i in kept]
        for line in path.read_text().splitlines():
            numbers = [float(v) for v in _NUMBER.findall(line)]
            if line.startswith("# Probe") and path == files[0]:
                locations.append(numbers[1:4])  # "# Probe <index> (x y z)"
            elif line and not line.startswith("#"):
                times.append(numbers[0])
                rows.append(numbers[1:])
    velocity = np.array(rows).reshape(len(times), len(locations), 3)
    return np.array(times), np.array(locations), velocity
