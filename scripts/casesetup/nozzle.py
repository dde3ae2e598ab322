"""The three-section nozzle of seed 001 (Fig. 1), read from ``caseParameters``, and its
closed-form measures: what the mesh, the DEM insertion, the checks and the air metrics
ask instead of recomputing inlet position, areas or ratios.

Coordinates: nozzle axis along +x, exit plane at x = 0, inlet at x = -length.
The inner profile is a mixing cylinder (diameter D1, length L1), a cone from D1 to D3
(length L2) and an acceleration cylinder (D3, L3). The outer surface of the nozzle body
is the inner profile offset radially by the wall thickness t.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from casesetup.errors import ParameterError
from casesetup.parameters import CaseParameters

# Stations closer than this along x are one station [m].
STATION_TOLERANCE = 1e-9


@dataclass(frozen=True)
class NozzleGeometry:
    """Inner profile and wall of the nozzle, in metres.

    Attributes
    ----------
    mixing_diameter, mixing_length : float
        D1 and L1 of the mixing section.
    contraction_length : float
        L2, length of the cone from D1 to D3.
    outlet_diameter, acceleration_length : float
        D3 and L3 of the aggregate (acceleration) section.
    wall_thickness : float
        Radial thickness t of the nozzle body (the outer radius is r_inner + t).
    """

    mixing_diameter: float
    mixing_length: float
    contraction_length: float
    outlet_diameter: float
    acceleration_length: float
    wall_thickness: float

    @property
    def length(self) -> float:
        """Nozzle length L1 + L2 + L3 [m]."""
        return self.mixing_length + self.contraction_length + self.acceleration_length

    @property
    def inlet_x(self) -> float:
        """Axial position of the inlet face, -(L1 + L2 + L3) [m]."""
        return -self.length

    @property
    def inlet_area(self) -> float:
        """Inlet cross-section pi D1^2 / 4 [m2]."""
        return math.pi * self.mixing_diameter**2 / 4

    @property
    def outlet_area(self) -> float:
        """Exit cross-section pi D3^2 / 4 [m2]."""
        return math.pi * self.outlet_diameter**2 / 4

    @property
    def area_ratio(self) -> float:
        """Inlet over exit cross-section (D1/D3)^2: the mean exit speed over the inlet's."""
        return self.inlet_area / self.outlet_area

    @property
    def internal_volume(self) -> float:
        """Volume inside the nozzle: two cylinders and a frustum [m3].

        V = pi/4 (D1^2 L1 + D3^2 L3) + pi L2 (R1^2 + R1 R3 + R3^2) / 3.
        """
        r1, r3 = self.mixing_diameter / 2, self.outlet_diameter / 2
        cylinders = math.pi * (r1**2 * self.mixing_length + r3**2 * self.acceleration_length)
        frustum = math.pi * self.contraction_length * (r1**2 + r1 * r3 + r3**2) / 3
        return cylinders + frustum

    @property
    def inner_wall_area(self) -> float:
        """Area of the inner nozzle surface, cylinders plus cone mantle [m2].

        A = pi D1 L1 + pi (R1 + R3) s + pi D3 L3, with slant s = sqrt(L2^2 + (R1 - R3)^2).
        """
        r1, r3 = self.mixing_diameter / 2, self.outlet_diameter / 2
        slant = math.hypot(self.contraction_length, r1 - r3)
        return (
            2 * math.pi * r1 * self.mixing_length
            + math.pi * (r1 + r3) * slant
            + 2 * math.pi * r3 * self.acceleration_length
        )

    def profile(self) -> list[tuple[float, float]]:
        """Corners ``(x, r)`` of the inner profile from the inlet to the exit."""
        r1, r3 = self.mixing_diameter / 2, self.outlet_diameter / 2
        x0 = self.inlet_x
        x1 = x0 + self.mixing_length
        x2 = x1 + self.contraction_length
        return [(x0, r1), (x1, r1), (x2, r3), (0.0, r3)]

    def body_stations(self, x_back: float) -> list[float]:
        """Corners of the outer profile from ``x_back`` (inside the nozzle) to the exit."""
        return [x_back] + [x for x, _ in self.profile() if x > x_back + STATION_TOLERANCE]

    def inner_radius(self, x: float | np.ndarray) -> np.ndarray:
        """Inner radius at ``x`` (piecewise linear; valid on the nozzle's length)."""
        xs, rs = zip(*self.profile(), strict=True)
        return np.interp(x, xs, rs)

    def outer_radius(self, x: float | np.ndarray) -> np.ndarray:
        """Outer radius of the nozzle body at ``x``."""
        return self.inner_radius(x) + self.wall_thickness


def nozzle_geometry(params: CaseParameters, need_wall: bool = True) -> NozzleGeometry:
    """Read and check the nozzle's dimensions (``geometry`` section).

    ``need_wall`` is False for scenes without the nozzle body (only its inside is meshed).
    """
    length = {
        key: params.scalar(f"geometry/{key}", gt=0)
        for key in (
            "mixingDiameter",
            "mixingLength",
            "contractionLength",
            "outletDiameter",
            "accelerationLength",
        )
    }
    if length["outletDiameter"] > length["mixingDiameter"]:
        raise ParameterError(
            f"{params.source}: parameter geometry/outletDiameter = "
            f"{length['outletDiameter']:g} must be "
            f"<= geometry/mixingDiameter = {length['mixingDiameter']:g} "
            "(the contraction section narrows the nozzle)",
        )
    wall = params.scalar("geometry/wallThickness", gt=0) if need_wall else 0.0
    return NozzleGeometry(
        mixing_diameter=length["mixingDiameter"],
        mixing_length=length["mixingLength"],
        contraction_length=length["contractionLength"],
        outlet_diameter=length["outletDiameter"],
        acceleration_length=length["accelerationLength"],
        wall_thickness=wall,
    )
