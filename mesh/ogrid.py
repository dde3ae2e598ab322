"""Structured mesh of the nozzle's inside: an O-grid swept through the three sections.

Each cross-section is a central square surrounded by four ring blocks; the sections are
joined by ruled surfaces, giving 5 transfinite blocks per section. The cross-sections
are split into structured triangles and the blocks swept along the axis, so the cells
are prisms and the exit plane is triangles, which the jet core's prisms (full scene)
continue face to face (gmsh 4.15's automatic pyramids on a quad interface left folded
tetrahedra behind).
The number of cells around the circumference N is a parameter of its own, scaled with
the level like every size: N chords lose 1 - sin(2 pi/N)/(2 pi/N) of the circle's area
(2.5 % at N = 16, 0.64 % at 32, 0.16 % at 64), the same fraction at the inlet and the
exit, so the exit velocity keeps the area ratio (D1/D3)^2.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field

import gmsh
from casesetup.nozzle import NozzleGeometry

# Square corners sit at this fraction of the radius: the central cells are then about
# 0.7 times the wall cells and the ring cells stay close to square.
CORNER_RADIUS_RATIO = 0.7
# Square corners and ring blocks are centred on the diagonals (45, 135, 225, 315 deg).
ANGLES = tuple(math.pi / 4 + j * math.pi / 2 for j in range(4))


@dataclass
class Station:
    """Points, curves and cross-section surfaces of one O-grid cross-section at x."""

    x: float
    radius: float
    centre: int
    corners: list[int]
    wall_points: list[int]
    wall_arcs: list[int]
    square_edges: list[int]
    spokes: list[int]
    surfaces: list[int] = field(default_factory=list)


@dataclass
class OGrid:
    """The nozzle-interior blocks and the entities other parts of the model attach to."""

    stations: list[Station]
    volumes: list[int]
    wall_surfaces: list[int]

    @property
    def inlet(self) -> Station:
        return self.stations[0]

    @property
    def exit(self) -> Station:
        return self.stations[-1]


def ring_points(x: float, radius: float) -> list[int]:
    """Four geo points on the circle of ``radius`` at x, at the O-grid's angles."""
    return [gmsh.model.geo.addPoint(x, radius * math.cos(a), radius * math.sin(a)) for a in ANGLES]


def circle_arcs(points: list[int], centre: int) -> list[int]:
    """Quarter arcs from point j to point j+1 about ``centre``."""
    return [gmsh.model.geo.addCircleArc(points[j], centre, points[(j + 1) % 4]) for j in range(4)]


def station(x: float, radius: float) -> Station:
    """An O-grid cross-section of ``radius`` at x: square, ring blocks, their surfaces."""
    geo = gmsh.model.geo
    centre = geo.addPoint(x, 0.0, 0.0)
    corners = ring_points(x, CORNER_RADIUS_RATIO * radius)
    wall = ring_points(x, radius)
    square = [geo.addLine(corners[j], corners[(j + 1) % 4]) for j in range(4)]
    spokes = [geo.addLine(corners[j], wall[j]) for j in range(4)]
    arcs = circle_arcs(wall, centre)
    st = Station(x, radius, centre, corners, wall, arcs, square, spokes)
    loops = [geo.addCurveLoop(square)] + [
        geo.addCurveLoop([square[j], spokes[(j + 1) % 4], -arcs[j], -spokes[j]]) for j in range(4)
    ]
    st.surfaces = [geo.addPlaneSurface([loop]) for loop in loops]
    return st


def ruled_quad(c0: int, c1: int, c2: int, c3: int) -> int:
    """Ruled surface bounded by four oriented curves."""
    geo = gmsh.model.geo
    return geo.addSurfaceFilling([geo.addCurveLoop([c0, c1, c2, c3])])


@dataclass
class Sweep:
    """The five blocks between two stations.

    Attributes
    ----------
    volumes : list of int
        Square block, then the four ring blocks.
    walls : list of int
        The ring blocks' outer surfaces (between the stations' wall arcs).
    along : list of int
        Lines from wall point j of the first station to wall point j of the second.
    swept : list of int
        Every surface made by the sweep (not the stations' cross-sections).
    """

    volumes: list[int]
    walls: list[int]
    along: list[int]
    swept: list[int]


def sweep(a: Station, b: Station, cells: int, ratio: float) -> Sweep:
    """Blocks from station ``a`` to ``b``: ``cells`` axial cells growing by ``ratio``."""
    geo = gmsh.model.geo
    mesh = geo.mesh
    inner = [geo.addLine(p, q) for p, q in zip(a.corners, b.corners, strict=True)]
    outer = [geo.addLine(p, q) for p, q in zip(a.wall_points, b.wall_points, strict=True)]
    for c in inner + outer:
        mesh.setTransfiniteCurve(c, cells + 1, "Progression", ratio)
    sides = [
        ruled_quad(a.square_edges[j], inner[(j + 1) % 4], -b.square_edges[j], -inner[j])
        for j in range(4)
    ]
    radials = [ruled_quad(a.spokes[j], outer[j], -b.spokes[j], -inner[j]) for j in range(4)]
    walls = [
        ruled_quad(a.wall_arcs[j], outer[(j + 1) % 4], -b.wall_arcs[j], -outer[j]) for j in range(4)
    ]
    shells = [[a.surfaces[0], b.surfaces[0], *sides]] + [
        [a.surfaces[j + 1], b.surfaces[j + 1], sides[j], walls[j], radials[j], radials[(j + 1) % 4]]
        for j in range(4)
    ]
    volumes = [geo.addVolume([geo.addSurfaceLoop(shell)]) for shell in shells]
    return Sweep(volumes, walls, outer, sides + radials + walls)


def structure(cross_sections: list[int], swept: list[int], volumes: list[int]) -> None:
    """Transfinite blocks made of prisms: triangulated cross-sections, quad sides."""
    mesh = gmsh.model.geo.mesh
    for s in cross_sections:
        mesh.setTransfiniteSurface(s)
    for s in swept:
        mesh.setTransfiniteSurface(s)
        mesh.setRecombine(2, s)
    for v in volumes:
        mesh.setTransfiniteVolume(v)


def set_counts(stations: list[Station], around: int, radial: int) -> None:
    """Nodes on the stations' curves: ``around`` cells round, ``radial`` across a ring block."""
    mesh = gmsh.model.geo.mesh
    for st in stations:
        for c in st.square_edges + st.wall_arcs:
            mesh.setTransfiniteCurve(c, around // 4 + 1)
        for c in st.spokes:
            mesh.setTransfiniteCurve(c, radial + 1)


def build_ogrid(nozzle: NozzleGeometry, around: int, axial_size: float, radial: int) -> OGrid:
    """Add the O-grid of the nozzle's inside to the current gmsh model (geo kernel).

    Parameters
    ----------
    nozzle : NozzleGeometry
        Inner profile.
    around : int
        Cells around the circumference (a multiple of 4).
    axial_size : float
        Cell length along the axis [m].
    radial : int
        Cells across a ring block.
    """
    stations = [station(x, r) for x, r in nozzle.profile()]
    set_counts(stations, around, radial)
    volumes: list[int] = []
    walls: list[int] = []
    swept: list[int] = []
    for a, b in itertools.pairwise(stations):
        cells = max(1, math.ceil((b.x - a.x) / axial_size - 1e-9))
        blocks = sweep(a, b, cells, 1.0)
        volumes += blocks.volumes
        walls += blocks.walls
        swept += blocks.swept
    structure([s for st in stations for s in st.surfaces], swept, volumes)
    return OGrid(stations=stations, volumes=volumes, wall_surfaces=walls)
