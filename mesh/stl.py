"""DEM wall surfaces: the boundary facets of the CFD mesh, as ASCII STL in metres.

The STL holds exactly the faces of the CFD patch (quads split in two), so the DEM walls
and the CFD walls coincide. Every facet is turned so that its normal points into the
fluid, following the rule its surface was registered with (see ``mesh.model``).
"""

from __future__ import annotations

from pathlib import Path

import gmsh
import meshio
import numpy as np
from casesetup.atomic import atomic_path

from mesh.model import ORIENTATIONS

# Quad (a, b, c, d) -> triangles (a, b, c) and (a, c, d).
_QUAD_SPLIT = np.array([[0, 1, 2], [0, 2, 3]])


def _into_fluid(triangles: np.ndarray, orientation: str) -> np.ndarray:
    """Flip the facets whose normal disagrees with ``orientation``."""
    if orientation not in ORIENTATIONS:
        raise ValueError(f"orientation {orientation!r} is not one of {', '.join(ORIENTATIONS)}")
    normal = np.cross(triangles[:, 1] - triangles[:, 0], triangles[:, 2] - triangles[:, 0])
    centre = triangles.mean(axis=1)
    if orientation in ("inward", "outward"):
        radial = centre.copy()
        radial[:, 0] = 0.0
        sign = np.einsum("ij,ij->i", normal, radial)
        wrong = sign > 0 if orientation == "inward" else sign < 0
    else:
        wrong = normal[:, 0] < 0 if orientation == "+x" else normal[:, 0] > 0
    out = triangles.copy()
    out[wrong] = out[wrong][:, ::-1]
    return out


def surface_triangles(surfaces: list[tuple[int, str]]) -> np.ndarray:
    """Facets of the meshed gmsh surfaces, shape (n, 3, 3), normals into the fluid.

    Parameters
    ----------
    surfaces : list of (int, str)
        gmsh surface tag and orientation rule (``mesh.model.ORIENTATIONS``).
    """
    node_tags, coords, _ = gmsh.model.mesh.getNodes()
    xyz = np.zeros((int(node_tags.max()) + 1, 3))
    xyz[node_tags.astype(int)] = coords.reshape(-1, 3)
    parts = []
    for tag, orientation in surfaces:
        types, _, nodes = gmsh.model.mesh.getElements(2, tag)
        for element_type, element_nodes in zip(types, nodes, strict=True):
            n = gmsh.model.mesh.getElementProperties(element_type)[3]
            faces = element_nodes.astype(int).reshape(-1, n)
            if n == 4:
                faces = faces[:, _QUAD_SPLIT].reshape(-1, 3)
            elif n != 3:
                raise ValueError(f"surface {tag} has elements with {n} nodes")
            parts.append(_into_fluid(xyz[faces], orientation))
    return np.concatenate(parts)


def facet_areas(triangles: np.ndarray) -> np.ndarray:
    """Area of each facet of an (n, 3, 3) array [m2]."""
    normal = np.cross(triangles[:, 1] - triangles[:, 0], triangles[:, 2] - triangles[:, 0])
    return 0.5 * np.linalg.norm(normal, axis=1)


def write_stl(path: Path, triangles: np.ndarray) -> None:
    """Write an ASCII STL (through meshio) atomically (`casesetup.atomic.atomic_path`)."""
    points = triangles.reshape(-1, 3)
    cells = [("triangle", np.arange(len(points)).reshape(-1, 3))]
    with atomic_path(path) as tmp:
        meshio.write(tmp, meshio.Mesh(points, cells), file_format="stl", binary=False)
