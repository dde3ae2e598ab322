"""The 3-D scenes: the nozzle alone, and the nozzle in a box-shaped jet domain with the wall.

The nozzle's inside is the structured O-grid (prisms, ``mesh.ogrid``). In the full scene
the jet domain is the box x in [-behind_exit, wall_distance], |y|, |z| <= half_width
minus the nozzle body. Downstream of the exit the O-grid goes on as the jet core
(prisms, ``mesh.jetcore``) to the sprayed wall; the rest is meshed with tetrahedra
sized by the distance to the nozzle's outside and to the jet core: the size of the
faces they start on, growing linearly with the distance (``growth_rate``) to the
far-field size. The nozzle's outer circles carry as many cells as its inner ones, so
the wall looks the same (same faceting) from both sides.
"""

from __future__ import annotations

import itertools
import math

import gmsh
from casesetup.mesh_spec import MeshSpec
from casesetup.nozzle import STATION_TOLERANCE

from mesh.jetcore import JetCore, Ring, build_jet_core, mantle_cell_size
from mesh.model import SceneModel, near_body_threshold
from mesh.ogrid import OGrid, build_ogrid, circle_arcs, ring_points

# Samples per parametric direction of each surface for the distance field: the
# largest nozzle surface (0.3 m long) is then sampled every 3 mm or finer.
DISTANCE_SAMPLING = 100


def _around(spec: MeshSpec) -> int:
    around = spec.sizes.circumferential_cells
    assert around is not None  # set for every 3-D scene
    return around


def _ring_cells(spec: MeshSpec) -> int:
    """Cells across the O-grid's ring blocks: N / 16, so every level scales them alike.

    The ring spans 0.3 of the radius, so its cells are 0.3 R / (N / 16) = 4.8 R / N
    across and 2 pi R / N around.
    """
    return max(1, round(_around(spec) / 16))


def _lip_cells(spec: MeshSpec) -> int:
    """Cells across the jet core's lip ring (the wall thickness t): N / 32."""
    return max(1, round(_around(spec) / 32))


def _ogrid(spec: MeshSpec) -> OGrid:
    return build_ogrid(spec.nozzle, _around(spec), spec.sizes.nozzle, _ring_cells(spec))


def _jet_core(spec: MeshSpec, og: OGrid, lip: Ring) -> JetCore:
    core, box = spec.jet_core, spec.box
    assert core is not None and box is not None
    return build_jet_core(
        og,
        lip,
        _around(spec),
        _ring_cells(spec),
        _lip_cells(spec),
        box.wall_distance,
        core.slope,
        spec.sizes.nozzle,
    )


def build_nozzle(spec: MeshSpec) -> SceneModel:
    """The inside of the nozzle only: inlet, inner wall and the exit face as atmosphere."""
    og = _ogrid(spec)
    gmsh.model.geo.synchronize()
    return SceneModel(
        patches={
            "inlet": og.inlet.surfaces,
            "nozzleWall": og.wall_surfaces,
            "atmosphere": og.exit.surfaces,
        },
        zones={"nozzle": og.volumes},
        stl={
            "nozzleWall": [(s, "inward") for s in og.wall_surfaces],
            "inlet": [(s, "+x") for s in og.inlet.surfaces],
        },
    )


def _box_faces(
    x0: float, x1: float, half: float, back_hole: list[int], front_hole: list[int]
) -> tuple[int, int, list]:
    """Faces of the box: back (with the nozzle's hole), front (with the jet core's), sides."""
    geo = gmsh.model.geo
    corners = [(-half, -half), (half, -half), (half, half), (-half, half)]
    back = [geo.addPoint(x0, y, z) for y, z in corners]
    front = [geo.addPoint(x1, y, z) for y, z in corners]
    back_edges = [geo.addLine(back[j], back[(j + 1) % 4]) for j in range(4)]
    front_edges = [geo.addLine(front[j], front[(j + 1) % 4]) for j in range(4)]
    along = [geo.addLine(back[j], front[j]) for j in range(4)]
    back_face = geo.addPlaneSurface([geo.addCurveLoop(back_edges), geo.addCurveLoop(back_hole)])
    front_face = geo.addPlaneSurface([geo.addCurveLoop(front_edges), geo.addCurveLoop(front_hole)])
    sides = [
        geo.addPlaneSurface(
            [geo.addCurveLoop([back_edges[j], along[(j + 1) % 4], -front_edges[j], -along[j]])]
        )
        for j in range(4)
    ]
    return back_face, front_face, sides


def _nozzle_body(spec: MeshSpec, og: OGrid, x_back: float) -> tuple[list[int], list[int], Ring]:
    """Outer surface of the nozzle body from the box's back face to the exit.

    Returns (circle at the back face, outer wall surfaces, outer circle at the exit).
    """
    geo = gmsh.model.geo
    mesh = geo.mesh
    nozzle, sizes = spec.nozzle, spec.sizes
    centres = {st.x: st.centre for st in og.stations}
    per_quarter = _around(spec) // 4
    rings = []
    for x in nozzle.body_stations(x_back):
        centre = next((c for xc, c in centres.items() if abs(xc - x) < STATION_TOLERANCE), None)
        if centre is None:
            centre = geo.addPoint(x, 0.0, 0.0)
        points = ring_points(x, float(nozzle.outer_radius(x)))
        arcs = circle_arcs(points, centre)
        for c in arcs:
            mesh.setTransfiniteCurve(c, per_quarter + 1)
        rings.append((x, points, arcs))
    walls = []
    for (xa, pa, aa), (xb, pb, ab) in itertools.pairwise(rings):
        along = [geo.addLine(p, q) for p, q in zip(pa, pb, strict=True)]
        n_axial = max(1, math.ceil((xb - xa) / sizes.nozzle - 1e-9))
        for c in along:
            mesh.setTransfiniteCurve(c, n_axial + 1)
        for j in range(4):
            loop = geo.addCurveLoop([aa[j], along[(j + 1) % 4], -ab[j], -along[j]])
            walls.append(geo.addSurfaceFilling([loop]))
    x_exit, exit_points, exit_arcs = rings[-1]
    lip = Ring(x_exit, float(nozzle.outer_radius(x_exit)), exit_points, exit_arcs)
    return rings[0][2], walls, lip


def _size_field(spec: MeshSpec, outer_walls: list[int]) -> None:
    """Tetrahedron sizes: grown from the nozzle's outside and from the jet core's mantle.

    Near the nozzle body, h = nozzle size + rate d (d the distance to its outer wall).
    Near the jet core, h = the size of its mantle's faces there (the mean of the prisms'
    length and their width around the lip ring, 2 pi (R3 + t)(1 + slope x / R3) / N)
    + rate d (d the distance outside the core's cone): the tetrahedra start at the
    size of the faces they sit on and grow at the same rate everywhere, so the jet's
    outer part, beyond the core, is meshed finer where the jet is narrow. At most the
    far-field size.
    """
    assert spec.jet_core is not None
    sizes, core = spec.sizes, spec.jet_core
    field = gmsh.model.mesh.field
    distance = field.add("Distance")
    field.setNumbers(distance, "SurfacesList", outer_walls)
    field.setNumber(distance, "Sampling", DISTANCE_SAMPLING)
    near_body = near_body_threshold(distance, sizes)
    r3 = spec.nozzle.outlet_diameter / 2
    along = "max(x, 0)"
    spread = f"(1 + {core.slope!r} * {along} / {r3!r})"  # of every radius of the core
    outer = r3 + spec.nozzle.wall_thickness  # the lip ring's radius at the exit
    around = f"({2 * math.pi * outer / _around(spec)!r} * {spread})"
    mantle = f"(0.5 * ({mantle_cell_size(sizes.nozzle, core.slope, r3, along)} + {around}))"
    outside = f"max(0, sqrt(y * y + z * z) - {outer!r} * {spread})"
    near_core = field.add("MathEval")
    field.setString(
        near_core, "F", f"min({sizes.jet!r}, {mantle} + {sizes.growth_rate!r} * {outside})"
    )
    size = field.add("Min")
    field.setNumbers(size, "FieldsList", [near_body, near_core])
    field.setAsBackgroundMesh(size)


def build_full(spec: MeshSpec) -> SceneModel:
    """Nozzle, jet domain and sprayed wall."""
    assert spec.box is not None
    geo = gmsh.model.geo
    box = spec.box
    og = _ogrid(spec)
    x_back = -box.behind_exit
    back_ring, outer_walls, lip = _nozzle_body(spec, og, x_back)
    core = _jet_core(spec, og, lip)
    back, front, sides = _box_faces(
        x_back, box.wall_distance, box.half_width, back_ring, core.end_ring.arcs
    )
    jet_shell = [back, front, *sides, *outer_walls, *core.mantle]
    jet = geo.addVolume([geo.addSurfaceLoop(jet_shell)])
    gmsh.model.geo.synchronize()

    _size_field(spec, outer_walls)

    nozzle_wall = og.wall_surfaces + outer_walls + core.annulus
    return SceneModel(
        patches={
            "inlet": og.inlet.surfaces,
            "nozzleWall": nozzle_wall,
            "sprayedWall": [front, *core.end],
            "atmosphere": [back, *sides],
        },
        zones={"nozzle": og.volumes, "jet": [*core.volumes, jet]},
        stl={
            "nozzleWall": [(s, "inward") for s in og.wall_surfaces]
            + [(s, "outward") for s in outer_walls]
            + [(s, "+x") for s in core.annulus],
            "sprayedWall": [(s, "-x") for s in (front, *core.end)],
            "inlet": [(s, "+x") for s in og.inlet.surfaces],
        },
        triangulate=core.mantle,
    )
