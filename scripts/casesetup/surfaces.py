"""Simple analytic wall surfaces as ASCII STL, for DEM-only scenes and tests.

The nozzle and the sprayed wall of the main scene come from the gmsh model (``python -m
mesh``); the slump test's cone and floor, and the walls of the contact tests, are
plain shapes written here. Coordinates in metres. Triangles are oriented so that their
normals point away from the axis (tubes, cones) or along +axis (disks, squares); LIGGGHTS
walls act on both sides, so the orientation matters only to ``fix insert/stream``, which
flips it to suit the insertion velocity.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from casesetup.atomic import atomic_path

_AXES = {"x": 0, "y": 1, "z": 2}


def _frame(axis: str) -> tuple[int, int, int]:
    """Indices of the axis and of the two in-plane coordinates, right-handed."""
    a = _AXES[axis]
    return a, (a + 1) % 3, (a + 2) % 3


def _write(path: Path, points: np.ndarray, triangles: np.ndarray) -> None:
    import meshio

    path.parent.mkdir(parents=True, exist_ok=True)
    mesh = meshio.Mesh(points, [("triangle", triangles)])
    with atomic_path(path) as tmp:
        meshio.write(tmp, mesh, file_format="stl", binary=False)


def square(path: Path, axis: str, position: float, half_width: float) -> None:
    """A square of side ``2 half_width`` normal to ``axis`` at ``axis = position``."""
    a, u, v = _frame(axis)
    points = np.zeros((4, 3))
    points[:, a] = position
    points[:, u] = [-half_width, half_width, half_width, -half_width]
    points[:, v] = [-half_width, -half_width, half_width, half_width]
    _write(path, points, np.array([[0, 1, 2], [0, 2, 3]]))


def disk(path: Path, axis: str, position: float, radius: float, segments: int = 48) -> None:
    """A disk of ``radius`` centred on ``axis`` at ``axis = position`` (a triangle fan)."""
    a, u, v = _frame(axis)
    angle = np.linspace(0, 2 * np.pi, segments, endpoint=False)
    points = np.zeros((segments + 1, 3))
    points[:, a] = position
    points[1:, u] = radius * np.cos(angle)
    points[1:, v] = radius * np.sin(angle)
    ring = np.arange(segments)
    triangles = np.column_stack([np.zeros(segments, int), 1 + ring, 1 + (ring + 1) % segments])
    _write(path, points, triangles)


def frustum(
    path: Path,
    axis: str,
    start: float,
    end: float,
    radius_start: float,
    radius_end: float,
    segments: int = 48,
    rings: int = 8,
) -> None:
    """The lateral surface of a cone frustum (a tube if both radii are equal).

    It runs along ``axis`` from ``start`` (radius ``radius_start``) to ``end`` (radius
    ``radius_end``), open at both ends, with ``rings`` bands of ``segments`` quads each.
    """
    a, u, v = _frame(axis)
    angle = np.linspace(0, 2 * np.pi, segments, endpoint=False)
    s = np.linspace(0.0, 1.0, rings + 1)
    along = start + s * (end - start)
    radius = radius_start + s * (radius_end - radius_start)
    points = np.zeros(((rings + 1) * segments, 3))
    points[:, a] = np.repeat(along, segments)
    points[:, u] = np.outer(radius, np.cos(angle)).ravel()
    points[:, v] = np.outer(radius, np.sin(angle)).ravel()
    triangles = []
    for i in range(rings):
        for j in range(segments):
            p, q = i * segments + j, i * segments + (j + 1) % segments
            triangles += [[p, p + segments, q + segments], [p, q + segments, q]]
    _write(path, points, np.array(triangles))
