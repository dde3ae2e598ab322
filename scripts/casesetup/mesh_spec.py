"""What to mesh: the scene, level and sizes read from a case's ``caseParameters``.

Every value is checked here, before gmsh starts, so bad input is refused with a
message naming the parameter, its value and the limit (``casesetup.ParameterError``).
Each scene reads only the parameters it uses (see docs/mesh.md). It is a parameter
reading, without gmsh, so it sits in casesetup: the run checks (`casesetup.check`,
`casesetup.coupling_checks`) read the cell sizes from it, and `mesh` builds from it.
"""

from __future__ import annotations

from dataclasses import dataclass

from casesetup import CaseParameters, ParameterError
from casesetup.nozzle import NozzleGeometry, nozzle_geometry

SCENES = ("full", "nozzle", "freeJet")
LEVELS = ("quick", "coarse", "medium", "fine")
MAX_WEDGE_ANGLE = 10.0  # [deg]; OpenFOAM's wedge is a small-angle approximation


@dataclass(frozen=True)
class JetBox:
    """The 3-D jet domain: a box around and in front of the nozzle, ended by the wall.

    Attributes
    ----------
    behind_exit : float
        The box starts at x = -behind_exit (the nozzle body pokes out through that face).
    half_width : float
        The box spans |y|, |z| <= half_width.
    wall_distance : float
        The sprayed wall is the face x = wall_distance.
    """

    behind_exit: float
    half_width: float
    wall_distance: float


@dataclass(frozen=True)
class JetCore:
    """The nozzle's O-grid continued downstream of the exit to the sprayed wall (full scene).

    Attributes
    ----------
    slope : float
        The O-grid's radius grows as D3/2 + slope x, every other radius of the core
        (the lip ring's, R3 + t at the exit) by the same factor; 0 makes a cylinder.
    """

    slope: float


@dataclass(frozen=True)
class FreeJetDomain:
    """The axisymmetric free-jet domain: x in [-behind_exit, length], r <= radius."""

    behind_exit: float
    length: float
    radius: float
    wedge_angle: float  # [deg], full opening angle of the one-cell wedge
    size_slope: float  # jet-cone cell size per metre from the exit, at factor 1
    cone_slope: float  # refined cone radius = R3 + cone_slope * x


@dataclass(frozen=True)
class MeshSizes:
    """Cell sizes and counts of one level (sizes already multiplied by the level's factor).

    Attributes
    ----------
    nozzle : float
        Axial cell length in the nozzle (and of the jet core's first cells) [m].
    jet : float
        The largest cell: away from the jet (full: ``farFieldCellSize``; freeJet:
        ``jetCellSize``, outside the refined cone) [m].
    growth_rate : float
        Unstructured cells grow by this much per metre of distance from the nozzle
        body and the jet (core or cone) [m/m].
    transition_length : float
        Distance over which the size grows from the nozzle size to ``jet``:
        (jet - nozzle) / growth_rate [m].
    circumferential_cells : int or None
        Cells around the nozzle, a multiple of 4 (None for the wedge).
    """

    nozzle: float
    jet: float
    growth_rate: float
    transition_length: float
    circumferential_cells: int | None


@dataclass(frozen=True)
class MeshSpec:
    """Everything the mesh generator needs for one scene at one level."""

    scene: str
    level: str
    factor: float
    nozzle: NozzleGeometry
    sizes: MeshSizes
    box: JetBox | None = None
    jet_core: JetCore | None = None
    free_jet: FreeJetDomain | None = None


def _refuse(params: CaseParameters, name: str, value: float, rule: str) -> ParameterError:
    return ParameterError(f"{params.source}: parameter {name} = {value:g} must be {rule}")


def _check_particles(params: CaseParameters, nozzle: NozzleGeometry) -> None:
    """A declared particle must pass through the nozzle exit."""
    if not params.has("particles"):
        return
    diameters = params.get("particles/diameters")
    values = [diameters] if isinstance(diameters, (int, float)) else list(diameters)
    for d in values:
        if isinstance(d, bool) or not isinstance(d, (int, float)) or d <= 0:
            raise ParameterError(
                f"{params.source}: parameter particles/diameters has entry {d!r}, "
                "which must be a number > 0"
            )
    largest = max(values)
    if largest >= nozzle.outlet_diameter:
        raise _refuse(
            params,
            "particles/diameters (largest)",
            largest,
            f"< geometry/outletDiameter = {nozzle.outlet_diameter:g} "
            "(a particle must pass through the nozzle exit)",
        )


def _behind_exit(params: CaseParameters, nozzle: NozzleGeometry) -> float:
    behind = params.scalar("geometry/domainBehindExit", gt=0)
    if behind >= nozzle.length:
        raise _refuse(
            params,
            "geometry/domainBehindExit",
            behind,
            f"< the nozzle length L1 + L2 + L3 = {nozzle.length:g} "
            "(the nozzle body reaches out through the back face; its inlet is fed from outside)",
        )
    return behind


def _outer_clearance(params: CaseParameters, name: str, nozzle: NozzleGeometry) -> float:
    value = params.scalar(name, gt=0)
    body = nozzle.mixing_diameter / 2 + nozzle.wall_thickness
    if value <= body:
        raise _refuse(params, name, value, f"> the nozzle's outer radius D1/2 + t = {body:g}")
    return value


def _sizes(params: CaseParameters, factor: float, nozzle: NozzleGeometry, scene: str) -> MeshSizes:
    h_nozzle = factor * params.scalar("mesh/nozzleCellSize", gt=0)
    around = None
    if scene != "freeJet":  # the wedge has no circumference
        # Every level scales the count like the sizes, so the levels are one family
        # (same blocks, every cell size times the factor): N = N_1 / factor.
        n_1 = params.scalar("mesh/circumferentialCells", ge=8)
        around = 4 * max(2, round(n_1 / (4 * factor)))
    if scene == "freeJet":
        h_jet = factor * params.scalar("mesh/jetCellSize", gt=0)
        transition = params.scalar("mesh/transitionLength", gt=0)
        rate = (h_jet - h_nozzle) / transition
    elif scene == "full":
        h_jet = factor * params.scalar("mesh/farFieldCellSize", gt=0)
        rate = factor * params.scalar("mesh/cellGrowthRate", gt=0, le=1)
        transition = (h_jet - h_nozzle) / rate
    else:
        h_jet, rate, transition = h_nozzle, 0.0, 0.0
    if scene != "nozzle" and h_jet < h_nozzle:
        name = "mesh/jetCellSize" if scene == "freeJet" else "mesh/farFieldCellSize"
        raise _refuse(
            params,
            name,
            h_jet / factor,
            f">= mesh/nozzleCellSize = {h_nozzle / factor:g} (cells grow away from the nozzle)",
        )
    return MeshSizes(
        nozzle=h_nozzle,
        jet=h_jet,
        growth_rate=rate,
        transition_length=transition,
        circumferential_cells=around,
    )


def _free_jet(params: CaseParameters, nozzle: NozzleGeometry) -> FreeJetDomain:
    fj = FreeJetDomain(
        behind_exit=_behind_exit(params, nozzle),
        length=params.scalar("geometry/freeJetLength", gt=0),
        radius=_outer_clearance(params, "geometry/freeJetRadius", nozzle),
        wedge_angle=params.scalar("mesh/wedgeAngle", gt=0, le=MAX_WEDGE_ANGLE),
        size_slope=params.scalar("mesh/freeJetSizeSlope", gt=0),
        cone_slope=params.scalar("mesh/freeJetConeSlope", gt=0),
    )
    cone_end = nozzle.outlet_diameter / 2 + fj.cone_slope * fj.length
    if cone_end >= fj.radius:
        limit = (fj.radius - nozzle.outlet_diameter / 2) / fj.length
        raise _refuse(
            params,
            "mesh/freeJetConeSlope",
            fj.cone_slope,
            f"< {limit:g} (the refined jet cone, radius D3/2 + slope * freeJetLength, "
            f"must end inside geometry/freeJetRadius = {fj.radius:g})",
        )
    return fj


def _jet_core(params: CaseParameters, nozzle: NozzleGeometry, box: JetBox) -> JetCore:
    core = JetCore(slope=params.scalar("mesh/jetCoreSlope", ge=0))
    # Every radius of the core grows by 1 + slope x / R3; the lip ring's outer one is R3 + t.
    r3, lip = nozzle.outlet_diameter / 2, nozzle.outlet_diameter / 2 + nozzle.wall_thickness
    if lip * (1 + core.slope * box.wall_distance / r3) >= box.half_width:
        limit = (box.half_width / lip - 1) * r3 / box.wall_distance
        raise _refuse(
            params,
            "mesh/jetCoreSlope",
            core.slope,
            f"< {limit:g} (the jet core, outer radius (D3/2 + t)(1 + slope wallDistance / "
            f"(D3/2)), must end inside geometry/domainHalfWidth = {box.half_width:g})",
        )
    return core


def read_spec(
    params: CaseParameters, level: str | None = None, scene: str | None = None
) -> MeshSpec:
    """Read the mesh specification of a case, checking every value it uses.

    Parameters
    ----------
    params : CaseParameters
        The case's parameter file.
    level, scene : str, optional
        Override ``mesh/level`` and ``scene/type``.

    Raises
    ------
    casesetup.ParameterError
        On a missing parameter or a value outside its limits.
    """
    scene = scene if scene is not None else params.word("scene/type", SCENES)
    if scene not in SCENES:
        raise ParameterError(f"scene {scene} is not one of {', '.join(SCENES)}")
    level = level if level is not None else params.word("mesh/level", LEVELS)
    if level not in LEVELS:
        raise ParameterError(f"level {level} is not one of {', '.join(LEVELS)}")
    factor = params.scalar(f"mesh/levelFactors/{level}", gt=0)

    nozzle = nozzle_geometry(params, need_wall=scene != "nozzle")
    _check_particles(params, nozzle)
    sizes = _sizes(params, factor, nozzle, scene)

    box = jet_core = free_jet = None
    if scene == "full":
        box = JetBox(
            behind_exit=_behind_exit(params, nozzle),
            half_width=_outer_clearance(params, "geometry/domainHalfWidth", nozzle),
            wall_distance=params.scalar("geometry/wallDistance", gt=0),
        )
        jet_core = _jet_core(params, nozzle, box)
    elif scene == "freeJet":
        free_jet = _free_jet(params, nozzle)
    return MeshSpec(
        scene=scene,
        level=level,
        factor=factor,
        nozzle=nozzle,
        sizes=sizes,
        box=box,
        jet_core=jet_core,
        free_jet=free_jet,
    )
