"""The DEM slump test (seed 001 section 3.4): cone, derived DEM variables, measurement.

The cone (Abrams frustum, top 100 mm, bottom 200 mm, height 300 mm in the full level)
stands on a steel floor at y = 0 with its axis along y (gravity along -y). It is filled
in passes (random packing, then settling), struck off at its top, lifted at
``liftSpeed``, and the material flows until ``flowTime`` has passed. A level scales
every length of the cone (not the particles) and sets the lift speed; the fill, settle
and flow times are given for the full cone and scale with sqrt(scale), as times of
gravity-driven motion over a length do (Froude similarity).

Measured on the final particles (``measure``):

height
    The highest point of the material, max(y_i + r_i) over all particles (the paper
    measures "the height of the highest point of the concrete").
slump
    ``filledHeight`` minus ``height``, with ``filledHeight`` the same highest point in
    the struck-off cone before lifting: the strike-off keeps the particles whose centre
    is below the cone's top, so the filled material stands up to one radius above it,
    and measuring both heights alike keeps that offset out of the slump.
spread
    The diameter of the material's footprint on the floor: twice the radius about the
    cone axis within which 95 % of the outer edges (rho_i + r_i, rho_i the particle
    centre's distance from the axis) of the floor-layer particles lie. Floor layer: the
    particles whose lowest point is within one smallest radius of the floor. The
    95th percentile ignores the few spheres that roll away from the heap, which a ruler
    laid across a real concrete patty would not count either; ``spreadMax`` (100 %) is
    reported beside it.

Both are also given relative to the cone (slump / height, spread / bottom diameter),
the form in which levels of different scale compare. ``maxSpeed`` and ``speed99`` (99th
percentile) of the particle speeds tell whether the material had come to rest.
"""

from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from casesetup.errors import ParameterError
from casesetup.parameters import CaseParameters
from casesetup.surfaces import frustum, square

LEVELS = ("quick", "full")
RESULT_FILE = "slumpResult.json"


@dataclass(frozen=True)
class SlumpScene:
    """The slump test of a case at its level; lengths in metres, times in seconds."""

    level: str
    scale: float
    top_radius: float
    bottom_radius: float
    height: float
    lift_speed: float
    floor_half_width: float
    overfill: float
    pass_time: float = 0.0
    settle_time: float = 0.0
    flow_time: float = 0.0

    @property
    def lift_time(self) -> float:
        """Time to lift the cone by its own height."""
        return self.height / self.lift_speed

    @property
    def volume(self) -> float:
        """Inner volume of the cone [m^3]."""
        r1, r2 = self.top_radius, self.bottom_radius
        return math.pi * self.height * (r1 * r1 + r1 * r2 + r2 * r2) / 3


def slump_scene(params: CaseParameters) -> SlumpScene:
    """The scene of ``params`` at ``slump/level``."""
    level = params.word("slump/level", LEVELS)
    scale = params.scalar(f"slump/levels/{level}/scale", gt=0)
    top = scale * params.scalar("slump/topDiameter", gt=0) / 2
    bottom = scale * params.scalar("slump/bottomDiameter", gt=0) / 2
    height = scale * params.scalar("slump/height", gt=0)
    d_max = max(params.vector("particles/diameters", 5))
    if 2 * top < 3 * d_max:
        raise ParameterError(
            f"{params.source}: the cone top at level {level} ({2 * top * 1e3:g} mm = "
            f"slump/levels/{level}/scale x slump/topDiameter) is narrower than 3 largest "
            f"particles ({3 * d_max * 1e3:g} mm): the fill would arch"
        )
    return SlumpScene(
        level=level,
        scale=scale,
        top_radius=top,
        bottom_radius=bottom,
        height=height,
        lift_speed=params.scalar(f"slump/levels/{level}/liftSpeed", gt=0),
        floor_half_width=scale * params.scalar("slump/floorHalfWidth", gt=0),
        overfill=params.scalar("slump/overfill", ge=0),
        pass_time=math.sqrt(scale) * params.scalar("slump/passTime", gt=0),
        settle_time=math.sqrt(scale) * params.scalar("slump/settleTime", ge=0),
        flow_time=math.sqrt(scale) * params.scalar("slump/flowTime", gt=0),
    )


def derived_variables(params: CaseParameters) -> dict[str, float]:
    """The LIGGGHTS variables of the slump scene (see :mod:`casesetup.dem_derived`)."""
    s = slump_scene(params)
    dt = params.scalar("dem/timeStep", gt=0)
    margin = max(params.vector("particles/diameters", 5))
    fill_top = s.height * (1 + s.overfill)
    top = fill_top + s.height + margin  # room for the lifted cone
    return {
        "slumpCone_topRadius": s.top_radius,
        "slumpCone_bottomRadius": s.bottom_radius,
        "slumpCone_height": s.height,
        "slumpCone_fillTop": fill_top,
        "slumpCone_liftSpeed": s.lift_speed,
        "slumpCone_liftSteps": round(s.lift_time / dt),
        "slumpCone_passSteps": round(s.pass_time / dt),
        "slumpCone_settleSteps": round(s.settle_time / dt),
        "slumpCone_flowSteps": round(s.flow_time / dt),
        "slumpCone_volume": s.volume,
        "demDomain_xlo": -s.floor_half_width - margin,
        "demDomain_xhi": s.floor_half_width + margin,
        "demDomain_ylo": -margin,
        "demDomain_yhi": top,
        "demDomain_zlo": -s.floor_half_width - margin,
        "demDomain_zhi": s.floor_half_width + margin,
    }


def write_geometry(params: CaseParameters, case: Path) -> list[Path]:
    """Write the cone's lateral surface and the floor as STL into ``constant/geometry``."""
    s = slump_scene(params)
    geometry = case / "constant" / "geometry"
    cone = geometry / "cone.stl"
    floor = geometry / "floor.stl"
    frustum(cone, "y", 0.0, s.height, s.bottom_radius, s.top_radius, segments=64, rings=12)
    square(floor, "y", 0.0, s.floor_half_width)
    return [cone, floor]


@dataclass(frozen=True)
class SlumpResult:
    """What the slump test measured; lengths in metres (definitions: module docstring)."""

    level: str
    coneHeight: float
    coneBottomDiameter: float
    particles: int
    particlesLost: int
    mass: float
    filledPackingFraction: float
    filledMassFractions: dict[str, float]
    filledHeight: float
    height: float
    slump: float
    spread: float
    spreadMax: float
    relativeSlump: float
    relativeSpread: float
    maxSpeed: float
    speed99: float


def measure(
    scene: SlumpScene,
    filled_y: np.ndarray,
    filled_radius: np.ndarray,
    x: np.ndarray,
    y: np.ndarray,
    z: np.ndarray,
    radius: np.ndarray,
    mass: np.ndarray,
    speed: np.ndarray,
) -> SlumpResult:
    """Slump and spread of the final particles (axis of the cone: x = z = 0).

    ``filled_y`` and ``filled_radius`` are the heights and radii of the particles in the
    filled, struck-off cone;
    their volume over the cone's gives ``filledPackingFraction``, their mass by diameter
    (in mm) ``filledMassFractions`` (the grading the cone holds); those missing at the
    end (rolled off the floor's edge) are ``particlesLost``.
    """
    if len(x) == 0:
        raise ValueError("no particles to measure")
    height = float(np.max(y + radius))
    filled_height = float(np.max(filled_y + filled_radius))
    floor_layer = y - radius < radius.min()
    filled_volume = 4 / 3 * np.pi * filled_radius**3
    diameters_mm = np.round(2e3 * filled_radius, 3)
    fractions = {
        f"{d:g}": float(filled_volume[diameters_mm == d].sum() / filled_volume.sum())
        for d in np.unique(diameters_mm)
    }
    edges = np.hypot(x, z)[floor_layer] + radius[floor_layer]
    spread = 2 * float(np.percentile(edges, 95))
    return SlumpResult(
        level=scene.level,
        coneHeight=scene.height,
        coneBottomDiameter=2 * scene.bottom_radius,
        particles=len(x),
        particlesLost=len(filled_radius) - len(x),
        mass=float(mass.sum()),
        filledPackingFraction=float(filled_volume.sum()) / scene.volume,
        filledMassFractions=fractions,
        filledHeight=filled_height,
        height=height,
        slump=filled_height - height,
        spread=spread,
        spreadMax=2 * float(edges.max()),
        relativeSlump=(filled_height - height) / scene.height,
        relativeSpread=spread / (2 * scene.bottom_radius),
        maxSpeed=float(speed.max()),
        speed99=float(np.percentile(speed, 99)),
    )


def read_dump(path: Path) -> dict[str, np.ndarray]:
    """Columns of a LIGGGHTS ``write_dump ... custom`` text file, by name."""
    lines = path.read_text().splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith("ITEM: ATOMS"))
    names = lines[start].split()[2:]
    data = np.loadtxt(lines[start + 1 :], ndmin=2)
    return {name: data[:, k] for k, name in enumerate(names)}


def report(params: CaseParameters, case: Path) -> SlumpResult:
    """Measure the run's dumps and write ``slumpResult.json`` in the case.

    Reads ``DEM/post/slumpFilled.dump`` (the struck-off cone before lifting) and
    ``DEM/post/slumpFinal.dump`` (the end of the flow).
    """
    from casesetup.atomic import write_atomic

    post = case / "DEM" / "post"
    filled = read_dump(post / "slumpFilled.dump")
    p = read_dump(post / "slumpFinal.dump")
    speed = np.sqrt(p["vx"] ** 2 + p["vy"] ** 2 + p["vz"] ** 2)
    scene = slump_scene(params)
    result = measure(
        scene, filled["y"], filled["radius"], p["x"], p["y"], p["z"], p["radius"], p["mass"], speed
    )
    write_atomic(case / RESULT_FILE, json.dumps(asdict(result), indent=2) + "\n")
    return result
