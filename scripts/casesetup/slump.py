"""The DEM slump test (seed 001 section 3.4): cone and derived DEM variables.

The cone (Abrams frustum, top 100 mm, bottom 200 mm, height 300 mm in the full level)
stands on a steel floor at y = 0 with its axis along y (gravity along -y). It is filled
in passes (random packing, then settling), struck off at its top, lifted at
``liftSpeed``, and the material flows until ``flowTime`` has passed. A level scales
every length of the cone (not the particles) and sets the lift speed; the fill, settle
and flow times are given for the full cone and scale with sqrt(scale), as times of
gravity-driven motion over a length do (Froude similarity).

The measurement of a finished run (slump, spread) is :mod:`postprocessing.slump`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

from casesetup.errors import ParameterError
from casesetup.parameters import CaseParameters
from casesetup.surfaces import frustum, square

LEVELS = ("quick", "full")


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
