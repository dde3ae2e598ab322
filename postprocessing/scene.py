"""What the metrics need to know about a run's scene, from its ``caseParameters``.

The geometry (jet axis, exit plane, sprayed wall, near-wall rule) is `casesetup.scene.Scene`,
the one object every layer asks; this adds what is sprayed at it.
"""

from __future__ import annotations

from dataclasses import dataclass

from casesetup import CaseParameters
from casesetup.scene import Scene, scene_from_parameters


@dataclass(frozen=True)
class RunScene:
    """Scene quantities used by the particle, collision and rebound metrics (SI units).

    Attributes
    ----------
    geometry : casesetup.scene.Scene
        Nozzle, exit plane x = 0, sprayed wall x = L_w (``geometry/wallDistance``) and
        the near-wall rule.
    particle_density : float
        ``particles/density`` [kg/m3]: mass of a particle = density * pi d^3 / 6.
    diameters : tuple of float
        ``particles/diameters``: the size classes [m].
    bonding_zone : float
        ``bonds/bondingZone`` [m]: the DEM's rebound zone (docs/formats.md kind 8).
    mass_rate : float
        ``particles/massRate`` [kg/s], the nominal insertion rate.
    """

    geometry: Scene
    particle_density: float
    diameters: tuple[float, ...]
    bonding_zone: float
    mass_rate: float

    @property
    def wall_distance(self) -> float:
        """L_w [m] (``geometry.wall_distance``)."""
        return self.geometry.wall_distance


def run_scene(params: CaseParameters) -> RunScene:
    """Read the `RunScene` from a case's parameters.

    Raises
    ------
    casesetup.ParameterError
        A needed parameter is missing or out of range (the message names it).
    """
    diameters = tuple(float(d) for d in params.get("particles/diameters"))
    return RunScene(
        geometry=scene_from_parameters(params),
        particle_density=params.scalar("particles/density", gt=0),
        diameters=tuple(sorted(diameters)),
        bonding_zone=params.scalar("bonds/bondingZone", gt=0),
        mass_rate=params.scalar("particles/massRate", ge=0),
    )
