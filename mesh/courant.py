"""Courant lengths of the cells of an OpenFOAM mesh, read from ``constant/polyMesh``.

The time step of a transient run is set by the largest Courant number
Co = 0.5 dt sum_f |phi_f| / V over the cells. With |phi_f| <= |U| |S_f|, a cell cannot
reach a Courant number above |U| dt / h_Co, where

    h_Co = 2 V / sum_f |S_f|

is its Courant length (an isotropic bound: a cube of edge a has a / 3, a regular
tetrahedron of edge a has a sqrt(6) / 18 = 0.136 a). For air moving along the nozzle
axis x (the nozzle and the jet core), only the axial face projections carry flux:

    h_x = 2 V / sum_f |S_f . e_x|

(a cube of edge a has a; a prism of length L along x has L, whatever its cross-section).
Faces of wedge patches count with their component in the cell's meridional plane only
(|S_f| sin(wedge angle / 2)): axisymmetric air crosses them with no swirl.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from casesetup.nozzle import NozzleGeometry

from mesh.polymesh import read_boundary, read_faces, read_labels, read_points


@dataclass(frozen=True)
class CourantLengths:
    """Per-cell volumes, centres and Courant lengths of a mesh.

    Attributes
    ----------
    volumes : ndarray
        Cell volumes V [m3] (divergence theorem over the faces, fan-triangulated about
        their average point as OpenFOAM does).
    centres : ndarray
        Cell centroids (n, 3) [m].
    isotropic : ndarray
        h_Co = 2 V / sum_f |S_f| [m].
    axial : ndarray
        h_x = 2 V / sum_f |S_f . e_x| [m].
    faces : ndarray
        Number of faces of each cell (4 a tetrahedron, 5 a prism, more a polyhedron).
    face_areas : ndarray
        Area vectors S_f (n_faces, 3) [m2].
    face_centres : ndarray
        Face centres (n_faces, 3) [m].
    owner, neighbour : ndarray
        The polyMesh's face-to-cell addressing.
    """

    volumes: np.ndarray
    centres: np.ndarray
    isotropic: np.ndarray
    axial: np.ndarray
    faces: np.ndarray
    face_areas: np.ndarray
    face_centres: np.ndarray
    owner: np.ndarray
    neighbour: np.ndarray


def _wedge_faces(boundary: Path, n_faces: int) -> np.ndarray:
    """Mask of the faces that lie on wedge patches."""
    mask = np.zeros(n_faces, dtype=bool)
    for patch in read_boundary(boundary):
        if re.search(r"\btype\s+wedge\s*;", patch.body):
            mask[patch.start_face : patch.start_face + patch.n_faces] = True
    return mask


def _face_geometry(
    points: np.ndarray, sizes: np.ndarray, flat: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Area vectors and centres of the faces, OpenFOAM's way (fan about the mean point)."""
    areas = np.zeros((len(sizes), 3))
    centres = np.zeros((len(sizes), 3))
    offsets = np.concatenate([[0], np.cumsum(sizes)])
    for n in np.unique(sizes):
        which = np.flatnonzero(sizes == n)
        vertices = points[flat[offsets[which][:, None] + np.arange(n)]]  # (m, n, 3)
        if n == 3:
            areas[which] = 0.5 * np.cross(
                vertices[:, 1] - vertices[:, 0], vertices[:, 2] - vertices[:, 0]
            )
            centres[which] = vertices.mean(axis=1)
            continue
        mean = vertices.mean(axis=1, keepdims=True)
        nxt = np.roll(vertices, -1, axis=1)
        tri_area = 0.5 * np.cross(vertices - mean, nxt - mean)  # (m, n, 3)
        tri_centre = (vertices + nxt + mean) / 3
        area = tri_area.sum(axis=1)
        weight = np.linalg.norm(tri_area, axis=2)
        areas[which] = area
        centres[which] = (weight[..., None] * tri_centre).sum(axis=1) / weight.sum(axis=1)[:, None]
    return areas, centres


def courant_lengths(poly_mesh: str | Path) -> CourantLengths:
    """Volumes, centres and Courant lengths of every cell of an ASCII polyMesh.

    Parameters
    ----------
    poly_mesh : str or Path
        A ``constant/polyMesh`` directory (points, faces, owner, neighbour, boundary).

    Returns
    -------
    CourantLengths
    """
    poly_mesh = Path(poly_mesh)
    points = read_points(poly_mesh / "points")
    sizes, flat = read_faces(poly_mesh / "faces")
    owner = read_labels(poly_mesh / "owner")
    neighbour = read_labels(poly_mesh / "neighbour")
    areas, face_centres = _face_geometry(points, sizes, flat)
    n_cells = int(max(owner.max(), neighbour.max())) + 1
    n_internal = len(neighbour)

    # Per-cell reference point (mean face centre), then the pyramid decomposition.
    cell_of = np.concatenate([owner, neighbour])
    face_of = np.concatenate([np.arange(len(owner)), np.arange(n_internal)])
    sign = np.concatenate([np.ones(len(owner)), -np.ones(n_internal)])
    count = np.bincount(cell_of, minlength=n_cells)
    ref = (
        np.stack(
            [np.bincount(cell_of, face_centres[face_of, k], n_cells) for k in range(3)], axis=1
        )
        / count[:, None]
    )
    height = face_centres[face_of] - ref[cell_of]
    pyramid = sign * np.einsum("ij,ij->i", areas[face_of], height) / 3
    volumes = np.bincount(cell_of, pyramid, n_cells)
    centroid = ref[cell_of] + 0.75 * height
    centres = (
        np.stack(
            [np.bincount(cell_of, pyramid * centroid[:, k], n_cells) for k in range(3)], axis=1
        )
        / volumes[:, None]
    )

    magnitude = np.linalg.norm(areas, axis=1)
    wedge = _wedge_faces(poly_mesh / "boundary", len(owner))
    if wedge.any():
        # Component of the wedge face's area vector in the meridional plane of its cell.
        radial = centres[owner[wedge]].copy()
        radial[:, 0] = 0.0
        radial /= np.linalg.norm(radial, axis=1, keepdims=True)
        s = areas[wedge]
        magnitude[wedge] = np.hypot(s[:, 0], np.einsum("ij,ij->i", s, radial))
    total = np.bincount(cell_of, magnitude[face_of], n_cells)
    axial = np.bincount(cell_of, np.abs(areas[face_of, 0]), n_cells)
    return CourantLengths(
        volumes=volumes,
        centres=centres,
        isotropic=2 * volumes / total,
        axial=2 * volumes / axial,
        faces=count,
        face_areas=areas,
        face_centres=face_centres,
        owner=owner,
        neighbour=neighbour,
    )


# h_Co of a regular tetrahedron of edge a: 2 V / S = 2 (a^3 / (6 sqrt 2)) / (sqrt 3 a^2).
REGULAR_TETRAHEDRON = np.sqrt(6) / 18


@dataclass(frozen=True)
class CourantMinimum:
    """The smallest Courant length of a set of cells and where it is.

    Attributes
    ----------
    length : float
        The smallest h [m].
    x, r : float
        Axial position and radius of that cell's centre [m].
    volume : float
        That cell's volume [m3].
    """

    length: float
    x: float
    r: float
    volume: float


def minimum(lengths: CourantLengths, h: np.ndarray, where: np.ndarray) -> CourantMinimum:
    """The cell of smallest ``h`` among the cells ``where`` is True."""
    index = np.flatnonzero(where)[np.argmin(h[where])]
    centre = lengths.centres[index]
    return CourantMinimum(
        length=float(h[index]),
        x=float(centre[0]),
        r=float(np.hypot(centre[1], centre[2])),
        volume=float(lengths.volumes[index]),
    )


def jet_minima(lengths: CourantLengths) -> tuple[CourantMinimum, CourantMinimum]:
    """Smallest isotropic and axial Courant lengths downstream of the exit plane (x > 0).

    That is where the air leaves the nozzle at full speed, along x.
    """
    jet = lengths.centres[:, 0] > 0
    return minimum(lengths, lengths.isotropic, jet), minimum(lengths, lengths.axial, jet)


# --- which cells set the time step: a model of the jet ----------------------------------

# Closed-form round jet used only to rank cells (not a result): potential core of
# B D, centreline U_0 B D / x beyond it, half-velocity radius D3/2 + S x, and a radial
# profile exp(-ln 2 (r / r_1/2)^m) that is nearly a top hat at the exit (m = 12) and
# Gaussian far downstream (m -> 2). B and S are standard k-epsilon's (docs/air_verification.md).
MODEL_DECAY_CONSTANT = 5.0
MODEL_SPREADING_RATE = 0.11


def model_velocity(points: np.ndarray, nozzle: NozzleGeometry) -> np.ndarray:
    """Modelled air velocity (n, 3) at ``points`` (n, 3), in units of the exit velocity U_0.

    Inside the nozzle, plug flow of speed (R3 / R(x))^2 along the wall's direction
    (radial part r R'(x) / R(x) of the axial one, as in a converging cone); behind the
    exit outside it, still air; downstream of the exit, the axial round jet above.
    """
    x = points[:, 0]
    r = np.hypot(points[:, 1], points[:, 2])
    r3 = nozzle.outlet_diameter / 2
    d3 = nozzle.outlet_diameter
    inside = (x < 0) & (x >= nozzle.inlet_x) & (r < nozzle.inner_radius(np.minimum(x, 0)))
    u = np.zeros((len(x), 3))
    xi = np.clip(x[inside], nozzle.inlet_x, 0)
    r_in = nozzle.inner_radius(xi)
    step = 1e-6
    dr_dx = (nozzle.inner_radius(np.minimum(xi + step, 0)) - nozzle.inner_radius(xi - step)) / (
        np.minimum(xi + step, 0) - (xi - step)
    )
    axial = (r3 / r_in) ** 2
    radial = axial * dr_dx / r_in  # times r: u_r = u_x r R' / R
    u[inside, 0] = axial
    u[inside, 1] = radial * points[inside, 1]
    u[inside, 2] = radial * points[inside, 2]
    jet = x >= 0
    xj = x[jet]
    centre = np.minimum(1.0, MODEL_DECAY_CONSTANT * d3 / np.maximum(xj, 1e-12))
    half = r3 + MODEL_SPREADING_RATE * xj
    power = 2 + 10 * np.exp(-xj / (MODEL_DECAY_CONSTANT * d3))
    u[jet, 0] = centre * np.exp(-np.log(2) * (r[jet] / half) ** power)
    return u


@dataclass(frozen=True)
class CourantCell:
    """A cell whose modelled Courant number is among the largest.

    Attributes
    ----------
    length : float
        Its effective Courant length L = U_0 dt / Co for the modelled jet [m]:
        the time step at Courant number 1 is L / U_0.
    x, r : float
        Its centre [m].
    faces : int
        Its number of faces (4 tetrahedron, 5 prism, more: a stitched prism).
    axial_length : float
        Its h_x [m].
    speed : float
        Modelled |U| / U_0 at its centre.
    """

    length: float
    x: float
    r: float
    faces: int
    axial_length: float
    speed: float


def courant_hot_spots(
    lengths: CourantLengths, nozzle: NozzleGeometry, count: int = 3
) -> tuple[list[CourantCell], float]:
    """The cells that set the time step of the modelled jet, and the nozzle's reference.

    Co = 0.5 dt sum_f |U_f . S_f| / V with U the modelled air (face centres),
    i.e. Co = U_0 dt / L per cell. Returns the ``count`` cells of smallest L and the
    smallest L of the nozzle's acceleration section (x < 0), where the air is as fast
    as at the exit in cells whose length along the flow is the nozzle cell size: a
    hot spot is a cell with L well below it, set by its shape rather than the flow.
    """
    flux = np.abs(
        np.einsum("ij,ij->i", model_velocity(lengths.face_centres, nozzle), lengths.face_areas)
    )
    n_cells = len(lengths.volumes)
    n_internal = len(lengths.neighbour)
    total = np.bincount(lengths.owner, flux, n_cells) + np.bincount(
        lengths.neighbour, flux[:n_internal], n_cells
    )
    rate = total / (2 * lengths.volumes)  # Co / (U_0 dt) [1/m]
    order = np.argsort(-rate)[:count]
    centres = lengths.centres
    speed = np.linalg.norm(model_velocity(centres, nozzle), axis=1)
    cells = [
        CourantCell(
            length=float(1 / rate[i]),
            x=float(centres[i, 0]),
            r=float(np.hypot(centres[i, 1], centres[i, 2])),
            faces=int(lengths.faces[i]),
            axial_length=float(lengths.axial[i]),
            speed=float(speed[i]),
        )
        for i in order
    ]
    x = centres[:, 0]
    section = (x < 0) & (x > -nozzle.acceleration_length) & (rate > 0)
    reference = float(1 / rate[section].max()) if section.any() else float("nan")
    return cells, reference
