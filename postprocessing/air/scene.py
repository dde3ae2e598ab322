"""The air metrics' scene: geometry and air properties from ``caseParameters``, and the
check of the ``air`` and ``cfd`` parameters before an air run.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from casesetup import CaseParameters, ParameterError, load_parameters
from casesetup.nozzle import NozzleGeometry, nozzle_geometry
from casesetup.scene import Scene

if TYPE_CHECKING:
    pass

MACH_WARNING = 0.3  # beyond it the incompressible density error ~M^2/2 exceeds 4 %


@dataclass(frozen=True)
class AirScene:
    """The geometry and air properties the metrics need, from ``caseParameters``.

    Attributes
    ----------
    scene : str
        ``scene/type``: full (nozzle, jet, sprayed wall) or freeJet (no wall).
    nozzle : NozzleGeometry
        The nozzle's inner profile, read and checked as the mesh reads it
        (``casesetup.nozzle.nozzle_geometry``; no wall thickness: only the inside is sampled).
    domain_end : float
        x where the domain ends downstream: the sprayed wall L_w (full) or
        ``geometry/freeJetLength`` (freeJet) [m].
    lateral_extent : float
        Half-width (full) or radius (freeJet) of the jet domain [m].
    wall : casesetup.scene.Scene or None
        The sprayed wall and its near-wall rule (full); None for the free jet.
    density, speed_of_sound : float
        ``air/density`` [kg/m3] and ``air/speedOfSound`` [m/s].
    """

    scene: str
    nozzle: NozzleGeometry
    domain_end: float
    lateral_extent: float
    wall: Scene | None
    density: float
    speed_of_sound: float


def air_scene(params: CaseParameters) -> AirScene:
    """Read :class:`AirScene` from a case's parameters (each value checked > 0)."""
    scene = params.word("scene/type", ("full", "freeJet"))
    nozzle = nozzle_geometry(params, need_wall=False)
    wall = None
    if scene == "full":
        wall = Scene(nozzle=nozzle, wall_distance=params.scalar("geometry/wallDistance", gt=0))
        end = wall.wall_distance
        lateral = params.scalar("geometry/domainHalfWidth", gt=0)
    else:
        end = params.scalar("geometry/freeJetLength", gt=0)
        lateral = params.scalar("geometry/freeJetRadius", gt=0)
    return AirScene(
        scene=scene,
        nozzle=nozzle,
        domain_end=end,
        lateral_extent=lateral,
        wall=wall,
        density=params.scalar("air/density", gt=0),
        speed_of_sound=params.scalar("air/speedOfSound", gt=0),
    )


def check_parameters(case_dir: str | Path) -> list[str]:
    """Check the ``air`` and ``cfd`` parameters of an air run before anything is computed.

    Returns
    -------
    list of str
        Warnings (the expected exit Mach number when incompressibility is doubtful).

    Raises
    ------
    casesetup.ParameterError
        A parameter is missing or outside its limits; the message names it, its value
        and the limit.
    """
    params = load_parameters(case_dir)
    scene = air_scene(params)
    u_in = params.scalar("air/inletVelocity", gt=0)
    params.scalar("air/viscosity", gt=0)
    params.scalar("air/inletTurbulenceIntensity", gt=0, le=0.5)
    params.scalar("air/mixingLengthFactor", gt=0, le=1)
    params.scalar("air/ambientTurbulentKE", gt=0)
    params.scalar("air/ambientDissipationRate", gt=0)
    params.word("air/kEpsilonConstants", ("standard", "roundJet"))
    mode = params.word("cfd/mode", ("steady", "transient"))
    n_procs = params.scalar("cfd/nProcs", ge=1)
    if n_procs != int(n_procs):
        raise ParameterError(
            f"{params.source}: parameter cfd/nProcs = {n_procs:g} must be a whole number"
        )
    if mode == "steady":
        params.scalar("cfd/steady/iterations", ge=1)
        for key in ("residualP", "residualU", "residualTurbulence"):
            params.scalar(f"cfd/steady/{key}", gt=0, lt=1)
        for key in ("relaxationU", "relaxationTurbulence"):
            params.scalar(f"cfd/steady/{key}", gt=0, le=1)
    else:
        end = params.scalar("cfd/transient/endTime", gt=0)
        dt = params.scalar("cfd/transient/deltaT", gt=0, le=end)
        params.scalar("cfd/transient/maxCourant", gt=0, le=10)
        params.scalar("cfd/transient/maxDeltaT", ge=dt)
        params.scalar("cfd/transient/writeInterval", gt=0, le=end)
    mach = u_in * scene.nozzle.area_ratio / params.scalar("air/speedOfSound", gt=0)
    if mach > MACH_WARNING:
        return [
            f"expected mean exit Mach number {mach:.2f} = air/inletVelocity (D1/D3)^2 / "
            f"air/speedOfSound exceeds {MACH_WARNING}: the incompressible model's density "
            f"error is about M^2/2 = {100 * mach**2 / 2:.0f} % there (SPEC section 2)"
        ]
    return []
