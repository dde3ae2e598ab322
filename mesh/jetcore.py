"""The jet core: the nozzle's O-grid continued from the exit to the sprayed wall, widening.

Downstream of the exit the air leaves at up to ~140 m/s along x and spreads like a
round jet, its half-velocity radius growing linearly with x. The core carries the
nozzle's structure on: the O-grid blocks (radius R3 at the exit) and a lip ring outside
them (R3 to R3 + t, whose upstream face is the nozzle's exit annulus), swept to the wall
with every radius scaled by 1 + slope x / R3 and the axial cells growing at the same
rate, so the cells keep their shape as they widen: the jet is resolved by the same
number of cells across its width at every x (the free-jet wedge's sizing, in 3-D), and
the air crosses prisms along their length, so no cell shape shortens the time step.
Its end face lies on the sprayed wall, so no tetrahedra meet it in the jet. The
unstructured jet domain starts on the core's outer mantle, which leaves the nozzle
body at its outer lip (a convex edge, no thin wedge of air between the annulus and the
jet). gmsh meshes the core as prisms; the quadrilaterals of its mantle are cut in two
for the jet domain's tetrahedra (``mesh.split``, no pyramids) and the prisms joined to
those halves after gmshToFoam (``mesh.stitch``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import gmsh

from mesh.ogrid import (
    OGrid,
    circle_arcs,
    ring_points,
    ruled_quad,
    set_counts,
    station,
    structure,
    sweep,
)


@dataclass(frozen=True)
class Ring:
    """A circle of four quarter arcs at x (the O-grid's angles)."""

    x: float
    radius: float
    points: list[int]
    arcs: list[int]


@dataclass
class JetCore:
    """The jet core's entities.

    Attributes
    ----------
    volumes : list of int
        The five O-grid blocks and the four lip-ring blocks.
    mantle : list of int
        The lip ring's outer surfaces, where the jet domain begins.
    end : list of int
        The downstream cross-section (x = length): part of the sprayed wall.
    end_ring : Ring
        The mantle's downstream circle, the edge of ``end``.
    annulus : list of int
        The lip ring's upstream face: the nozzle's exit annulus (a wall).
    """

    volumes: list[int]
    mantle: list[int]
    end: list[int]
    end_ring: Ring
    annulus: list[int]


# The core's first cells are this many nozzle cell sizes long. Air crossing a widening
# prism also crosses its sloped sides: its Courant length L / (1 + L / lambda) is below
# its length L, with lambda ~2.1 nozzle sizes measured for the ring prisms at slope
# 0.12 (lambda scales with the radial cell width, so with the level): cells of 2
# nozzle sizes keep it at or above the nozzle prisms' own (docs/mesh.md).
FIRST_CELL_RATIO = 2.0
# Axial cell lengths grow as first (1 + GROWTH_FRACTION slope x / R3), slower than the
# cross-section (1 + slope x / R3): long prisms near the exit, about isotropic ones
# (length ~ width) from x ~ 0.5 m to the sprayed wall, where the jet stagnates.
AXIAL_GROWTH_FRACTION = 0.25


def axial_cells(first: float, r3: float, growth: float, length: float) -> tuple[int, float]:
    """Cells along the core and their growth ratio.

    Cell lengths follow first (1 + growth x / R3): a geometric progression of ratio
    q = exp(growth first / R3), ln(1 + growth length / R3) / ln q cells, rounded up
    (length / first for growth 0).
    """
    if growth == 0:
        return max(1, math.ceil(length / first - 1e-9)), 1.0
    log_ratio = growth * first / r3
    cells = math.ceil(math.log1p(growth * length / r3) / log_ratio - 1e-9)
    return max(1, cells), math.exp(log_ratio)


def _annulus(inner: Ring, outer: Ring, cells: int) -> tuple[list[int], list[int]]:
    """Quarter annuli between two rings at one x: (spokes, surfaces)."""
    geo = gmsh.model.geo
    spokes = [geo.addLine(p, q) for p, q in zip(inner.points, outer.points, strict=True)]
    for c in spokes:
        geo.mesh.setTransfiniteCurve(c, cells + 1)
    surfaces = [
        geo.addPlaneSurface(
            [geo.addCurveLoop([inner.arcs[j], spokes[(j + 1) % 4], -outer.arcs[j], -spokes[j]])]
        )
        for j in range(4)
    ]
    return spokes, surfaces


def _lip(x: float, radius: float, centre: int, around: int) -> Ring:
    points = ring_points(x, radius)
    ring = Ring(x, radius, points, circle_arcs(points, centre))
    for c in ring.arcs:
        gmsh.model.geo.mesh.setTransfiniteCurve(c, around // 4 + 1)
    return ring


def build_jet_core(
    og: OGrid,
    lip: Ring,
    around: int,
    radial: int,
    lip_cells: int,
    length: float,
    slope: float,
    nozzle_size: float,
) -> JetCore:
    """Add the jet core downstream of the O-grid ``og`` to the current gmsh model.

    Parameters
    ----------
    og : OGrid
        The nozzle's O-grid; the core starts on its exit station.
    lip : Ring
        The nozzle body's outer circle at the exit (radius R3 + t), meshed with
        ``around`` cells.
    around, radial : int
        The O-grid's cells around and across a ring block.
    lip_cells : int
        Cells across the lip ring.
    length : float
        The core ends at x = length [m] (the sprayed wall).
    slope : float
        The O-grid's radius grows as R3 + slope x; every radius grows by that factor.
    nozzle_size : float
        The nozzle's axial cell length [m]; the core's first cells are
        FIRST_CELL_RATIO times longer.
    """
    r3 = og.exit.radius
    scale = 1 + slope * length / r3
    cells, ratio = axial_cells(
        FIRST_CELL_RATIO * nozzle_size, r3, AXIAL_GROWTH_FRACTION * slope, length
    )

    end = station(length, r3 * scale)
    set_counts([end], around, radial)
    core = sweep(og.exit, end, cells, ratio)
    end_lip = _lip(length, lip.radius * scale, end.centre, around)
    exit_wall = Ring(0.0, r3, og.exit.wall_points, og.exit.wall_arcs)
    end_wall = Ring(length, end.radius, end.wall_points, end.wall_arcs)
    spokes_0, annulus = _annulus(exit_wall, lip, lip_cells)
    spokes_1, end_annulus = _annulus(end_wall, end_lip, lip_cells)
    geo = gmsh.model.geo
    along = [geo.addLine(p, q) for p, q in zip(lip.points, end_lip.points, strict=True)]
    for c in along:
        geo.mesh.setTransfiniteCurve(c, cells + 1, "Progression", ratio)
    sides = [ruled_quad(spokes_0[j], along[j], -spokes_1[j], -core.along[j]) for j in range(4)]
    mantle = [
        ruled_quad(lip.arcs[j], along[(j + 1) % 4], -end_lip.arcs[j], -along[j]) for j in range(4)
    ]
    ring_blocks = [
        geo.addVolume(
            [
                geo.addSurfaceLoop(
                    [
                        annulus[j],
                        end_annulus[j],
                        core.walls[j],
                        mantle[j],
                        sides[j],
                        sides[(j + 1) % 4],
                    ]
                )
            ]
        )
        for j in range(4)
    ]
    volumes = core.volumes + ring_blocks
    structure([*end.surfaces, *annulus, *end_annulus], [*core.swept, *sides, *mantle], volumes)
    return JetCore(
        volumes=volumes,
        mantle=mantle,
        end=[*end.surfaces, *end_annulus],
        end_ring=end_lip,
        annulus=annulus,
    )


def mantle_cell_size(nozzle_size: float, slope: float, r3: float, x: str) -> str:
    """gmsh MathEval expression of the core's axial cell length at ``x`` (an expression)."""
    first = FIRST_CELL_RATIO * nozzle_size
    return f"({first!r} * (1 + {AXIAL_GROWTH_FRACTION * slope!r} * {x} / {r3!r}))"
