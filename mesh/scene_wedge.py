"""The free-jet scene: the nozzle blowing into open air, as a one-cell axisymmetric wedge.

The meridional half-plane (x, r >= 0) holds the nozzle's inside (structured quads per
section), its wall body (not meshed), and the air around and in front of it up to
``freeJetLength`` downstream and ``freeJetRadius`` out; it is meshed with quads (a few
triangles remain) and revolved by the wedge angle about the x axis in one layer,
symmetric about z = 0: hexahedra, and prisms where a cell touches the axis or was a
triangle. Cells in the jet cone r <= R3 + coneSlope x grow with the distance x from
the exit, so the half-velocity radius of a round jet (r_1/2 ~ 0.094 x) is spanned by
about 0.094 / (factor sizeSlope) cells at every x; outside the cone they grow towards
the far-field size at the rate set by the transition length.
"""

from __future__ import annotations

import math

import gmsh
from casesetup.mesh_spec import MeshSpec

from mesh.model import SceneModel, near_body_threshold

FRONTAL_DELAUNAY_QUADS = 8  # gmsh 2-D algorithm that leaves right triangles to pair up


def _even_boundary(loop: list[int], spare: int) -> None:
    """Give the loop an even number of mesh edges, adding one on ``spare`` if needed.

    Blossom recombination pairs all triangles into quads only if their number is even,
    i.e. if the boundary has an even number of edges; otherwise whole regions stay
    triangles (prisms after revolving).
    """
    gmsh.model.mesh.generate(1)
    edges = {c: len(gmsh.model.mesh.getElements(1, abs(c))[1][0]) for c in loop}
    gmsh.model.mesh.clear()
    if sum(edges.values()) % 2:
        gmsh.model.mesh.setTransfiniteCurve(abs(spare), edges[spare] + 2)


def _size_fields(spec: MeshSpec, near_curves: list[int]) -> None:
    """Background size: min of the near-nozzle threshold and the jet-cone law."""
    assert spec.free_jet is not None
    fj, sizes = spec.free_jet, spec.sizes
    field = gmsh.model.mesh.field
    growth = (sizes.jet - sizes.nozzle) / sizes.transition_length
    r3 = spec.nozzle.outlet_diameter / 2
    distance = field.add("Distance")
    field.setNumbers(distance, "CurvesList", near_curves)
    field.setNumber(distance, "Sampling", 200)
    near = near_body_threshold(distance, sizes)
    field.setNumber(near, "StopAtDistMax", 1)
    slope = spec.factor * fj.size_slope
    cone_size = f"max({sizes.nozzle!r}, {slope!r} * max(x, 0))"
    cone_radius = f"({r3!r} + {fj.cone_slope!r} * max(x, 0))"
    radius = "sqrt(y * y + z * z)"
    outside = f"max(0, {radius} - {cone_radius})"
    cone = field.add("MathEval")
    field.setString(
        cone,
        "F",
        f"min(max({sizes.jet!r}, {cone_size}), {cone_size} + {growth!r} * {outside})",
    )
    both = field.add("Min")
    field.setNumbers(both, "FieldsList", [near, cone])
    field.setAsBackgroundMesh(both)


def _progression(first: float, slope: float, length: float) -> tuple[int, float]:
    """Cells and ratio of a geometric progression whose cells grow like max(first, slope x).

    Cell k has length first * q^k with q = 1 + slope, so far from the start a cell is
    ``slope`` times its distance from the start; n cells fill ``length``.
    """
    ratio = 1 + slope
    cells = math.ceil(math.log(1 + length * slope / first) / math.log(ratio) - 1e-9)
    return max(1, cells), ratio


def build_free_jet(spec: MeshSpec) -> SceneModel:
    """Nozzle and open air downstream, axisymmetric wedge with front/back wedge patches."""
    assert spec.free_jet is not None
    geo = gmsh.model.geo
    mesh = geo.mesh
    nozzle, sizes, fj = spec.nozzle, spec.sizes, spec.free_jet
    profile = nozzle.profile()
    r3 = profile[-1][1]
    slope = spec.factor * fj.size_slope

    # Every cell that touches the axis is in a structured block (nozzle sections and the
    # jet cone), so it meets the axis along an edge and revolves into a prism.
    radial = max(
        math.ceil(profile[0][1] / sizes.nozzle - 1e-9), math.ceil(fj.cone_slope / slope - 1e-9)
    )
    axis = [geo.addPoint(x, 0.0, 0.0) for x, _ in profile]
    wall = [geo.addPoint(x, r, 0.0) for x, r in profile]
    spokes = [geo.addLine(a, w) for a, w in zip(axis, wall, strict=True)]
    sections, inner_wall = [], []
    for k in range(len(profile) - 1):
        along = geo.addLine(axis[k], axis[k + 1])
        side = geo.addLine(wall[k], wall[k + 1])
        n_axial = max(1, math.ceil((profile[k + 1][0] - profile[k][0]) / sizes.nozzle - 1e-9))
        for c in (along, side):
            mesh.setTransfiniteCurve(c, n_axial + 1)
        sections.append(
            geo.addPlaneSurface([geo.addCurveLoop([along, spokes[k + 1], -side, -spokes[k]])])
        )
        inner_wall.append(side)

    # Jet cone r <= R3 + coneSlope x, cells growing along x (see _progression).
    far_axis = geo.addPoint(fj.length, 0.0, 0.0)
    far_cone = geo.addPoint(fj.length, r3 + fj.cone_slope * fj.length, 0.0)
    cone_axis = geo.addLine(axis[-1], far_axis)
    cone_outlet = geo.addLine(far_axis, far_cone)
    cone_edge = geo.addLine(wall[-1], far_cone)
    n_jet, ratio = _progression(sizes.nozzle, slope, fj.length)
    for c in (cone_axis, cone_edge):
        mesh.setTransfiniteCurve(c, n_jet + 1, "Progression", ratio)
    for c in (*spokes, cone_outlet):
        mesh.setTransfiniteCurve(c, radial + 1)
    cone = geo.addPlaneSurface(
        [geo.addCurveLoop([cone_axis, cone_outlet, -cone_edge, -spokes[-1]])]
    )
    for s in (*sections, cone):
        mesh.setTransfiniteSurface(s)
        mesh.setRecombine(2, s)

    # Air around the nozzle and the cone: one unstructured surface, recombined to quads.
    x_back = -fj.behind_exit
    body = [
        geo.addPoint(x, float(nozzle.outer_radius(x)), 0.0)
        for x in reversed(nozzle.body_stations(x_back))
    ]
    far_edge = geo.addPoint(fj.length, fj.radius, 0.0)
    back_edge = geo.addPoint(x_back, fj.radius, 0.0)
    outlet = geo.addLine(far_cone, far_edge)
    lateral = geo.addLine(far_edge, back_edge)
    back = geo.addLine(back_edge, body[-1])
    outer_wall = [geo.addLine(body[k + 1], body[k]) for k in range(len(body) - 1)]
    annulus = geo.addLine(body[0], wall[-1])
    air_loop = [cone_edge, outlet, lateral, back, *reversed(outer_wall), annulus]
    air = geo.addPlaneSurface([geo.addCurveLoop(air_loop)])
    mesh.setRecombine(2, air)
    mesh.setAlgorithm(2, air, FRONTAL_DELAUNAY_QUADS)

    # Revolve the half-plane into a wedge symmetric about z = 0.
    angle = math.radians(fj.wedge_angle)
    sources = [(2, s) for s in [*sections, cone, air]]
    geo.rotate(sources, 0, 0, 0, 1, 0, 0, -angle / 2)
    out = geo.revolve(sources, 0, 0, 0, 1, 0, 0, angle, numElements=[1], recombine=True)
    geo.synchronize()
    _size_fields(spec, [*outer_wall, annulus])
    _even_boundary(air_loop, lateral)

    volumes = [tag for dim, tag in out if dim == 3]
    tops = [out[i - 1][1] for i, (dim, _) in enumerate(out) if dim == 3]
    swept = {tag for dim, tag in out if dim == 2} - set(tops)

    def sweep_of(curves: list[int]) -> list[int]:
        """The revolved surfaces whose boundary holds one of ``curves``."""
        found = []
        for s in swept:
            edges = {abs(t) for _, t in gmsh.model.getBoundary([(2, s)], oriented=False)}
            if edges & set(curves):
                found.append(s)
        return sorted(found)

    return SceneModel(
        patches={
            "inlet": sweep_of([spokes[0]]),
            "nozzleWall": sweep_of([*inner_wall, *outer_wall, annulus]),
            "atmosphere": sweep_of([cone_outlet, outlet, lateral, back]),
            "back": [s for _, s in sources],
            "front": tops,
        },
        zones={"nozzle": volumes[: len(sections)], "jet": volumes[len(sections) :]},
    )
