"""The scene's geometry, one object every Python consumer asks (SPEC section 1).

The nozzle axis is the x axis (y = z = 0) and the jet runs along +x; the nozzle exit is
the plane x = 0 and its inlet the plane x = -(L1 + L2 + L3) (`NozzleGeometry`); the
sprayed wall is the plane x = L_w (``geometry/wallDistance``), its normal pointing back
into the domain (-x). "Within d of the wall" is `Scene.near_wall`: x >= L_w - d, for
the report's near-wall zone d_w and for the DEM's bonding zone alike. The DEM styles
get the same plane and zone from the generated LIGGGHTS variables (``geometry_wallDistance``,
``bonds_bondingZone``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from casesetup.nozzle import NozzleGeometry, nozzle_geometry
from casesetup.parameters import CaseParameters

JET_AXIS = (1.0, 0.0, 0.0)
EXIT_X = 0.0  # [m] the nozzle exit plane


@dataclass(frozen=True)
class Scene:
    """The nozzle, the jet and the sprayed wall, in metres.

    Attributes
    ----------
    nozzle : NozzleGeometry
        The nozzle's inner profile (and wall thickness, 0 for a case without the body).
    wall_distance : float
        L_w: the sprayed wall is the plane x = L_w.

    The rebound planes (distances from the wall where rebound speeds are taken) are not
    here: the DEM's event fix has them (``liggghts_inputs/*/output.lmp``) and writes them
    into the event file's header, which the post-processing reads: one table.
    """

    nozzle: NozzleGeometry
    wall_distance: float

    @property
    def jet_axis(self) -> tuple[float, float, float]:
        """Unit vector of the jet, +x."""
        return JET_AXIS

    @property
    def exit_x(self) -> float:
        """x of the nozzle exit plane [m]."""
        return EXIT_X

    @property
    def wall_normal(self) -> tuple[float, float, float]:
        """Unit normal of the sprayed wall, into the domain (-x)."""
        return (-JET_AXIS[0], -JET_AXIS[1], -JET_AXIS[2])

    @property
    def inlet_x(self) -> float:
        """x of the nozzle inlet face [m] (`NozzleGeometry.inlet_x`)."""
        return self.nozzle.inlet_x

    def distance_to_wall(self, x: ArrayLike) -> NDArray[np.float64]:
        """Distance L_w - x of points at ``x`` from the sprayed wall [m]."""
        return self.wall_distance - np.asarray(x, dtype=np.float64)

    def near_wall_start(self, depth: float) -> float:
        """x where the zone within ``depth`` of the wall begins, L_w - depth [m]."""
        return self.wall_distance - depth

    def near_wall(self, x: ArrayLike, depth: float) -> NDArray[np.bool_]:
        """Whether points at ``x`` are within ``depth`` of the wall: x >= L_w - depth."""
        return np.asarray(x) >= self.near_wall_start(depth)


def scene_from_parameters(params: CaseParameters) -> Scene:
    """Read the `Scene` of a case with a sprayed wall (``geometry`` section).

    The nozzle body's thickness is read when the case gives it (0 otherwise).

    Raises
    ------
    casesetup.ParameterError
        A needed parameter is missing or out of range (the message names it).
    """
    return Scene(
        nozzle=nozzle_geometry(params, need_wall=params.has("geometry/wallThickness")),
        wall_distance=params.scalar("geometry/wallDistance", gt=0),
    )
