"""Shooting: velocity from pressure, the shooting segments, the run and the DEM box.

Velocity (seed 000 section 2.3, Fig. 5, "a linear relationship" between concrete
velocity and shooting pressure, without numbers in the text; SPEC section 4's assumed
fit): v = v_ref + s (p - p_ref), with ``shooting/velocityFit`` {referencePressure,
referenceVelocity, slope}. Every particle leaves with speed v in a direction drawn
uniformly (in solid angle) within ``shooting/spreadHalfAngle`` theta of the +x axis
(assumed: the divergence the air gives a real jet; the seed states only the speed).

Segments (seed 000 section 2.2(3)): the nozzle is the cylinder of diameter D_n and
length L_s ending at the exit plane x = 0. A segment fills it with the concrete of
one period; every particle moves at least v cos(theta) along x, so the whole segment
has left the nozzle after L_s / (v cos theta), and the next segment is generated then:
period dt_s = N_s dt with N_s = ceil(L_s / (v cos(theta) dt)) DEM steps. Its mass is
Q rho_c dt_s (Q = ``shooting/concreteFlow``, rho_c the mix's bulk density), so the
mass rate is exactly Q rho_c; its solid fraction Q / (v cos(theta) A_n) must stay below
``MAX_SEGMENT_SOLID_FRACTION``.

Run: n_s = ceil(T_shoot / dt_s) segments (T_shoot = the level's shootingTime), then
the flight time of the last segment, L / (v cos theta), and the level's settleTime.

Target: the square of half-width H = D_n / 2 + L tan(theta) + the drop over the
flight under gravity across the jet (1/2 g t^2) + ``targetWall/margin``, centred on the
axis, its surface at x = L (``shooting/distance``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from casesetup.errors import ParameterError
from casesetup.parameters import CaseParameters
from casesetup.shooting.mix import mix_from_parameters

# Random placement without overlap of a few hundred spheres in a cylinder is quick
# well below the random sequential jamming limit (~0.38); the segments are ~0.05.
MAX_SEGMENT_SOLID_FRACTION = 0.25

LEVELS = ("quick", "full")


def shooting_velocity(params: CaseParameters) -> float:
    """v = v_ref + s (p - p_ref) [m/s] for ``shooting/pressure`` p (refused if <= 0)."""
    p = params.scalar("shooting/pressure", gt=0)
    p_ref = params.scalar("shooting/velocityFit/referencePressure", gt=0)
    v_ref = params.scalar("shooting/velocityFit/referenceVelocity", gt=0)
    slope = params.scalar("shooting/velocityFit/slope", ge=0)
    v = v_ref + slope * (p - p_ref)
    if v <= 0:
        raise ParameterError(
            f"{params.source}: shooting/pressure = {p:g} Pa gives a velocity {v:g} m/s "
            f"from shooting/velocityFit; it must be > 0 (p > {p_ref - v_ref / slope:g} Pa)"
        )
    return v


@dataclass(frozen=True)
class ShootingPlan:
    """Everything of the run that follows from the parameters.

    Attributes
    ----------
    velocity : float
        Exit speed v [m/s].
    spread : float
        Spread half-angle theta [rad].
    mass_rate : float
        Q rho_c [kg/s].
    nozzle_radius, segment_length : float
        [m].
    segment_steps, segments : int
        DEM steps per segment period and number of segments.
    segment_period, segment_mass : float
        [s], [kg].
    segment_solid_fraction : float
    flight_time : float
        L / (v cos theta) [s].
    settle_steps : int
        DEM steps after the last segment (its flight and the settling time).
    end_time : float
        Simulated time of the run [s].
    distance, target_half_width : float
        L and H [m].
    target_ball_diameter : float
        [m].
    box : tuple of 6 float
        DEM box (xlo, xhi, ylo, yhi, zlo, zhi) [m].
    """

    velocity: float
    spread: float
    mass_rate: float
    nozzle_radius: float
    segment_length: float
    segment_steps: int
    segments: int
    segment_period: float
    segment_mass: float
    segment_solid_fraction: float
    flight_time: float
    settle_steps: int
    end_time: float
    distance: float
    target_half_width: float
    target_ball_diameter: float
    box: tuple[float, float, float, float, float, float]

    def summary(self) -> str:
        return (
            f"shooting at {self.velocity:.4g} m/s (spread {math.degrees(self.spread):.3g} deg), "
            f"{self.mass_rate:.4g} kg/s: {self.segments} segments of "
            f"{self.segment_mass * 1e3:.4g} g "
            f"every {self.segment_period * 1e3:.4g} ms (solid fraction "
            f"{self.segment_solid_fraction:.3g}), flight {self.flight_time * 1e3:.4g} ms, "
            f"run {self.end_time:.4g} s; target {2 * self.target_half_width:.3g} m square "
            f"at {self.distance:g} m"
        )


def level_value(params: CaseParameters, key: str) -> float:
    """``run/levels/<run/level>/<key>``."""
    level = params.word("run/level", LEVELS)
    return params.scalar(f"run/levels/{level}/{key}", ge=0)


def shooting_plan(params: CaseParameters) -> ShootingPlan:
    """The case's shooting plan, checked (refusals name parameter, value and limit)."""
    mix = mix_from_parameters(params)
    dt = params.scalar("dem/timeStep", gt=0)
    v = shooting_velocity(params)
    theta = math.radians(params.scalar("shooting/spreadHalfAngle", ge=0, lt=45))
    flow = params.scalar("shooting/concreteFlow", gt=0) / 3600.0
    distance = params.scalar("shooting/distance", gt=0)
    radius = 0.5 * params.scalar("shooting/nozzleDiameter", gt=0)
    length = params.scalar("shooting/segmentLength", gt=0)
    d_max = max(max(mix.mortar.diameters), max(mix.aggregate.diameters))
    if d_max >= radius:
        raise ParameterError(
            f"{params.source}: the largest particle ({d_max:g} m) must be smaller than the "
            f"nozzle radius shooting/nozzleDiameter / 2 = {radius:g} m"
        )
    if length < 2 * d_max:
        raise ParameterError(
            f"{params.source}: shooting/segmentLength = {length:g} m must be >= two largest "
            f"particle diameters ({2 * d_max:g} m)"
        )
    vx = v * math.cos(theta)
    steps = math.ceil(length / (vx * dt) - 1e-9)
    period = steps * dt
    fraction = flow / (vx * math.pi * radius**2)
    if fraction > MAX_SEGMENT_SOLID_FRACTION:
        raise ParameterError(
            f"{params.source}: shooting/concreteFlow at {v:.3g} m/s fills the nozzle to a "
            f"solid fraction {fraction:.3g} > {MAX_SEGMENT_SOLID_FRACTION} (raise "
            "shooting/nozzleDiameter)"
        )
    shooting_time = level_value(params, "shootingTime")
    settle = level_value(params, "settleTime")
    segments = max(1, math.ceil(shooting_time / period - 1e-9))
    flight = distance / vx
    settle_steps = math.ceil((flight + settle) / dt)
    _, gy, gz = params.vector("dem/gravity")
    gravity = math.hypot(gy, gz)  # across the jet
    margin = params.scalar("targetWall/margin", ge=0)
    half = radius + distance * math.tan(theta) + 0.5 * gravity * flight**2 + margin
    ball = params.scalar("targetWall/ballDiameter", gt=0)
    pad = 2 * d_max
    box = (
        -length - pad,
        distance + 2 * ball + pad,
        -half - pad,
        half + pad,
        -half - pad,
        half + pad,
    )
    return ShootingPlan(
        velocity=v,
        spread=theta,
        mass_rate=flow * mix.concrete_density,
        nozzle_radius=radius,
        segment_length=length,
        segment_steps=steps,
        segments=segments,
        segment_period=period,
        segment_mass=flow * mix.concrete_density * period,
        segment_solid_fraction=fraction,
        flight_time=flight,
        settle_steps=settle_steps,
        end_time=segments * period + settle_steps * dt,
        distance=distance,
        target_half_width=half,
        target_ball_diameter=ball,
        box=box,
    )
