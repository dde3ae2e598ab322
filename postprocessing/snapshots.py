"""Particle snapshots ``DEM/post/particles_<step>.vtk`` (docs/formats.md), read with VTK.

A snapshot is legacy VTK POLYDATA, one vertex per particle, with ``TIME`` and ``STEP``
field data and the point arrays ``id``, ``type``, ``diameter``, ``velocity``,
``angularVelocity`` and ``nBonds``. VTK's reader is the maintained parser; this module
only checks that what it returns is whole, because VTK reports a truncated file as a
logged warning (binary) or not at all (ASCII cut inside a number), never as an error.
"""

from __future__ import annotations

import re
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from postprocessing.errors import CorruptInputError

SNAPSHOT_PATTERN = re.compile(r"^particles_(\d+)\.vtk$")

REQUIRED_ARRAYS = ("id", "diameter", "velocity")

_VTK_ASCII = 1  # vtkDataReader::GetFileType() of an ASCII file


@dataclass(frozen=True)
class ParticleSnapshot:
    """The particles of one DEM output step, in SI units.

    Attributes
    ----------
    path : Path
        The file read.
    time : float
        Simulated time [s] (field data ``TIME``).
    step : int
        DEM step number (field data ``STEP``).
    position, velocity : ndarray, shape (n, 3)
        Particle centres [m] and velocities [m/s].
    ids : ndarray, shape (n,)
        LIGGGHTS tags (unique within a snapshot, stable over the run).
    diameter : ndarray, shape (n,)
        Physical diameters [m].
    n_bonds : ndarray or None, shape (n,)
        Intact bonds per particle; ``None`` when the file has no ``nBonds`` array.
    """

    path: Path
    time: float
    step: int
    position: NDArray[np.float64]
    velocity: NDArray[np.float64]
    ids: NDArray[np.int64]
    diameter: NDArray[np.float64]
    n_bonds: NDArray[np.int64] | None

    @property
    def count(self) -> int:
        """Number of particles."""
        return len(self.ids)

    @property
    def speed(self) -> NDArray[np.float64]:
        """Particle speeds ``|v|`` [m/s]."""
        return np.linalg.norm(self.velocity, axis=1)


def find_snapshots(post_dir: Path) -> tuple[list[Path], list[Path]]:
    """Complete snapshot files of ``post_dir`` sorted by step, and the ``.part`` ones.

    Parameters
    ----------
    post_dir : Path
        The run's ``DEM/post`` directory (it may not exist).

    Returns
    -------
    complete, incomplete : list of Path
        ``particles_<step>.vtk`` files in step order, and files still being written
        (``particles_<step>.vtk.part``), which are never read.
    """
    if not post_dir.is_dir():
        return [], []
    complete = sorted(
        (p for p in post_dir.iterdir() if SNAPSHOT_PATTERN.match(p.name)),
        key=lambda p: int(SNAPSHOT_PATTERN.match(p.name).group(1)),
    )
    incomplete = sorted(post_dir.glob("particles_*.vtk.part"))
    return complete, incomplete


def _declares_no_points(path: Path) -> bool:
    """True when the file holds a ``POINTS 0 <type>`` line (ASCII or binary legacy VTK)."""
    with path.open("rb") as f:
        return any(line.startswith(b"POINTS 0 ") for line in f)


def read_snapshot(path: Path) -> ParticleSnapshot:
    """Read one particle snapshot and check that it is complete.

    Parameters
    ----------
    path : Path
        A ``particles_<step>.vtk`` file.

    Returns
    -------
    ParticleSnapshot

    Raises
    ------
    CorruptInputError
        VTK reported an error or warning while reading, a required array (``id``,
        ``diameter``, ``velocity``) or the ``TIME``/``STEP`` field data is missing, an
        array's length differs from the number of points, a value is not finite, or an
        ASCII file does not end with a line end (cut mid-number).
    """
    import pyvista as pv
    from vtkmodules.vtkCommonCore import vtkLogger
    from vtkmodules.vtkIOLegacy import vtkPolyDataReader

    if path.stat().st_size == 0:
        raise CorruptInputError(path, "empty file")
    # VTK's own stderr lines would only repeat the error raised below.
    vtkLogger.SetStderrVerbosity(vtkLogger.VERBOSITY_OFF)
    reader = vtkPolyDataReader()
    reader.SetFileName(str(path))
    reader.ReadAllScalarsOn()
    reader.ReadAllVectorsOn()
    reader.ReadAllFieldsOn()
    with pv.VtkErrorCatcher(send_to_logging=False) as caught:
        reader.Update()
    alerts = [" ".join(event.alert.split()) for event in caught.events]
    # VTK warns on every empty point set, also one it wrote itself; a file that
    # declares no points (the first output steps of a run) is complete.
    if alerts == ["No points read!"] and _declares_no_points(path):
        alerts = []
    if alerts:
        raise CorruptInputError(path, f"VTK could not read it ({alerts[0]})")
    if reader.GetFileType() == _VTK_ASCII and not _ends_with_newline(path):
        raise CorruptInputError(path, "truncated (ASCII file does not end with a line end)")
    mesh = pv.wrap(reader.GetOutput())
    n = mesh.n_points
    for name in ("TIME", "STEP"):
        if name not in mesh.field_data or len(mesh.field_data[name]) != 1:
            raise CorruptInputError(path, f"field data '{name}' is missing")
    arrays = {}
    for name, width in (("id", 1), ("diameter", 1), ("velocity", 3), ("nBonds", 1)):
        if name in mesh.point_data:
            arrays[name] = np.asarray(mesh.point_data[name])
        elif n == 0:  # VTK writes no point data for an empty snapshot
            arrays[name] = np.zeros((0, width) if width > 1 else 0)
        elif name in REQUIRED_ARRAYS:
            raise CorruptInputError(path, f"point array '{name}' is missing")
        else:
            continue
        expected = (n, width) if width > 1 else (n,)
        if arrays[name].shape != expected:
            raise CorruptInputError(
                path, f"'{name}' has shape {arrays[name].shape}, expected {expected}"
            )
    snapshot = ParticleSnapshot(
        path=path,
        time=float(mesh.field_data["TIME"][0]),
        step=int(mesh.field_data["STEP"][0]),
        position=np.asarray(mesh.points, dtype=np.float64).reshape(n, 3),
        velocity=arrays["velocity"].astype(np.float64),
        ids=arrays["id"].astype(np.int64),
        diameter=arrays["diameter"].astype(np.float64),
        n_bonds=arrays["nBonds"].astype(np.int64) if "nBonds" in arrays else None,
    )
    for name in ("position", "velocity", "diameter"):
        if not np.all(np.isfinite(getattr(snapshot, name))):
            raise CorruptInputError(path, f"'{name}' holds NaN or Inf")
    if np.unique(snapshot.ids).size != n:
        raise CorruptInputError(path, "particle ids are not unique")
    return snapshot


def read_snapshots(paths: Sequence[Path], progress: bool = True) -> list[ParticleSnapshot]:
    """Read snapshots in order, with a progress bar on a terminal.

    Parameters
    ----------
    paths : sequence of Path
        Snapshot files, in step order.
    progress : bool, default: True
        Show a progress bar when standard error is a terminal.

    Returns
    -------
    list of ParticleSnapshot
    """
    return list(_iterate(paths, progress))


def _iterate(paths: Sequence[Path], progress: bool) -> Iterator[ParticleSnapshot]:
    from tqdm import tqdm

    # disable=None: tqdm shows the bar only on a terminal, so logs stay clean.
    for path in tqdm(
        paths, desc="particle snapshots", unit="file", disable=None if progress else True
    ):
        yield read_snapshot(path)


def _ends_with_newline(path: Path) -> bool:
    with path.open("rb") as handle:
        handle.seek(-1, 2)
        return handle.read(1) == b"\n"
