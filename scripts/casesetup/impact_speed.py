"""The highest impact speed a particle of the shotcrete scene can reach: a justified bound.

The DEM step must resolve the fastest contact (:mod:`casesetup.timestep_guard`), and the
Hertz contact time shortens with the impact speed as v^-1/5. The bound, for the smallest
particle (the one the air accelerates most):

1. the air is nowhere faster than ``PROFILE_PEAK`` times the mean nozzle exit speed
   air/inletVelocity (D1/D3)^2 (continuity through the nozzle; the peak-to-mean ratio of
   the 1/7 power-law profile of turbulent pipe flow, (n+1)(2n+1)/(2 n^2) = 1.224 for
   n = 7, Schlichting, *Boundary-Layer Theory*, ch. 20; the quick mesh's air alone has
   its maximum at 1.08 times the mean exit speed);
2. the particle sits in air of that speed over the whole path from the nozzle inlet to
   the sprayed wall (mixing + contraction + acceleration length + wall distance), starting
   at the insertion velocity: v dv/ds = K(d, u - v) (u - v) / m with the single-particle
   drag of the case's law (Wen-Yu / Schiller-Naumann C_D with the 0.44 cap, voidage
   factor 1). The real air decays within ~0.2 m of the exit, so this over-estimates the
   drag's work several times over; a particle inserted faster than the air only slows, so
   the drag part is max(v_in, v(path));
3. gravity adds at most sqrt(2 g H) over the domain height H = 2 geometry/domainHalfWidth
   (energy: v^2 grows by 2 g H at most, so v grows by at most sqrt(2 g H)).

Two particles approach each other at most at twice that (a rebounding particle meets an
incoming one; restitution < 1, so a rebound is never faster than its impact).

For the shotcrete defaults (4 mm, v_in = 3.84 m/s, 1.57 m path, exit air 129.8 m/s) the
drag part is 48.7 m/s (39.8 m/s in air at the mean exit speed; the coupled runs measured
38-40 m/s as the fastest 4 mm particle), plus 4.4 m/s of fall: 53.1 m/s.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from casesetup import contact_theory as ct
from casesetup.insertion import insertion_plan
from casesetup.parameters import CaseParameters
from casesetup.scene import scene_from_parameters

PROFILE_PEAK = 8 * 15 / (2 * 7**2)  # u_max / u_mean of the 1/7 power-law pipe profile
CD_CAP = 0.44  # Newton regime of the drag law (SPEC section 5)
_STEPS = 2000  # RK4 steps along the path (converged to < 1e-6 relative)


@dataclass(frozen=True)
class ImpactSpeedBound:
    """The parts of the bound (see the module docstring) [m/s, m]."""

    air_speed: float
    path_length: float
    diameter: float
    insertion_speed: float
    drag_speed: float
    fall_speed: float

    @property
    def speed(self) -> float:
        """Highest speed of a particle [m/s]: max(v_in, drag) + fall."""
        return max(self.insertion_speed, self.drag_speed) + self.fall_speed

    def describe(self) -> str:
        """One line naming each part."""
        return (
            f"{self.diameter * 1e3:g} mm particle from v_in = {self.insertion_speed:.4g} m/s in "
            f"{self.air_speed:.4g} m/s air over {self.path_length:.4g} m: "
            f"{self.drag_speed:.4g} m/s, + fall {self.fall_speed:.3g} m/s"
        )


def drag_coefficient_times_re(re: float) -> float:
    """C_D Re of a single sphere: 24 (1 + 0.15 Re^0.687) below Re = 1000, 0.44 Re above."""
    return 24.0 * (1.0 + 0.15 * re**0.687) if re < 1000.0 else CD_CAP * re


def drag_limited_speed(
    diameter: float,
    density: float,
    air_speed: float,
    air_density: float,
    air_viscosity: float,
    start_speed: float,
    path_length: float,
) -> float:
    """Speed after ``path_length`` in uniform air of ``air_speed``, from ``start_speed``.

    Integrates v dv/ds = F(u - v) / m with F(w) = 3 pi mu d w C_D Re / 24 (single sphere,
    Stokes form of the drag times C_D Re / 24), by RK4 in s.
    """
    mass = ct.sphere_mass(diameter, density)

    def slope(v: float) -> float:
        w = air_speed - v
        re = air_density * diameter * abs(w) / air_viscosity
        force = 3 * math.pi * air_viscosity * diameter * w * drag_coefficient_times_re(re) / 24
        return force / (mass * v)

    v = start_speed
    h = path_length / _STEPS
    for _ in range(_STEPS):
        k1 = slope(v)
        k2 = slope(v + 0.5 * h * k1)
        k3 = slope(v + 0.5 * h * k2)
        k4 = slope(v + h * k3)
        v += h * (k1 + 2 * k2 + 2 * k3 + k4) / 6
    return v


def impact_speed_bound(params: CaseParameters) -> ImpactSpeedBound:
    """The bound of the case's highest particle speed (module docstring)."""
    inlet = params.scalar("air/inletVelocity", gt=0)
    scene = scene_from_parameters(params)
    air_speed = PROFILE_PEAK * inlet * scene.nozzle.area_ratio
    plan = insertion_plan(params)
    path = float(scene.distance_to_wall(scene.inlet_x))
    d_min = min(params.vector("particles/diameters", 5))
    drag = drag_limited_speed(
        d_min,
        params.scalar("particles/density", gt=0),
        air_speed,
        params.scalar("air/density", gt=0),
        params.scalar("air/viscosity", gt=0),
        plan.velocity,
        path,
    )
    g = math.hypot(*params.vector("dem/gravity"))
    height = 2 * params.scalar("geometry/domainHalfWidth", gt=0)
    return ImpactSpeedBound(
        air_speed=air_speed,
        path_length=path,
        diameter=d_min,
        insertion_speed=plan.velocity,
        drag_speed=drag,
        fall_speed=math.sqrt(2 * g * height),
    )
