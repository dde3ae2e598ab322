"""The DEM time-step guard: is ``dem/timeStep`` safe for the case's materials and speeds?

Three limits, each a fraction of a characteristic time of the fastest contact; the safe
step is the smallest of them (SPEC section 7):

Rayleigh
    ``dt <= timestepGuard/rayleighFraction * T_R`` with T_R the Rayleigh time of the
    smallest particle (:func:`casesetup.contact_theory.rayleigh_time`). It bounds the step
    in dense packings, where a disturbance crosses several contacts per step otherwise.
Hertz contact
    ``dt <= t_c / timestepGuard/stepsPerContact`` with t_c the elastic Hertz contact time
    at the highest expected impact speed, for the two smallest particles
    (particle-particle) and the smallest particle on steel (particle-steel).
Bond oscillation
    ``dt <= T_b / timestepGuard/stepsPerContact`` with T_b = 2 pi / omega the period of
    the fastest mode of a bond between the two smallest particles (only when the case
    has a ``bonds`` section). With k_n = S_n A, k_t = S_t A, A = pi R_B^2,
    J = pi R_B^4 / 2, R_B = lambda r, m the particle mass and I = 2/5 m r^2, the modes
    of a bonded pair of equal spheres are: normal 2 k_n / m, shear with the rolling it
    drives 7 k_t / m, bending S_n J / I, twisting 2 S_t J / I (omega^2 each); sqrt(m/k_n)
    is the bond spring's time scale.
Paste film (only with ``contacts/cohesionModel paste``)
    ``dt <= timestepGuard/filmFraction * m*/c``, m*/c the relaxation time of the paste's
    film dashpot (:mod:`casesetup.paste`), for the smallest particle on the sprayed wall
    (if ``paste/toWall``) and for two smallest particles. The explicit update of a
    dashpot multiplies the velocity by 1 - dt/tau per step instead of exp(-dt/tau):
    (dt/tau)^2/2 = 0.5 % per step at 0.1, stable up to 2 (the film's momentum budget is
    exact at any step).

The highest expected impact speed is ``timestepGuard/maxImpactSpeed``; ``auto`` takes
the justified bound of :mod:`casesetup.impact_speed` (the drag-limited speed of the
smallest particle in air at the peak nozzle exit speed over the whole path, from its
insertion speed, plus a fall over the domain height). Particle-steel contacts use that
speed, particle-particle contacts twice it (two particles meeting head on).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from casesetup import contact_theory as ct
from casesetup.errors import ParameterError
from casesetup.impact_speed import impact_speed_bound
from casesetup.parameters import CaseParameters
from casesetup.paste import paste_law


class TimestepError(ParameterError):
    """``dem/timeStep`` exceeds the safe step; the message names the limit and the safe step."""


@dataclass(frozen=True)
class StepLimit:
    """One limit on the DEM step.

    Attributes
    ----------
    criterion : str
        What is resolved, e.g. ``"Hertz contact particle-steel"``.
    reference_time : float
        The characteristic time [s]: Rayleigh time, contact duration or bond period.
    fraction : float
        Largest allowed ``dt / reference_time``.
    parameter : str
        The ``caseParameters`` entry that sets ``fraction``.
    parameter_value : float
        Its value (the fraction itself, or steps per contact with fraction = 1 / steps).
    detail : str
        The contact or particle the limit was computed for.
    impact_speed : float or None
        The impact speed of a contact limit [m/s].
    """

    criterion: str
    reference_time: float
    fraction: float
    parameter: str
    parameter_value: float
    detail: str
    impact_speed: float | None = None

    @property
    def max_step(self) -> float:
        """Largest safe step of this limit [s]."""
        return self.fraction * self.reference_time


@dataclass(frozen=True)
class TimestepCheck:
    """The case's DEM step against all its limits."""

    time_step: float
    limits: tuple[StepLimit, ...]
    max_impact_speed: float
    impact_speed_source: str

    @property
    def binding(self) -> StepLimit:
        """The limit with the smallest safe step."""
        return min(self.limits, key=lambda limit: limit.max_step)

    @property
    def safe_step(self) -> float:
        """Largest step that satisfies every limit [s]."""
        return self.binding.max_step

    @property
    def proposed_step(self) -> float:
        """The safe step rounded down to three significant digits [s]."""
        exponent = math.floor(math.log10(self.safe_step)) - 2
        return math.floor(self.safe_step / 10**exponent) * 10**exponent

    @property
    def ok(self) -> bool:
        """Whether ``time_step`` satisfies every limit."""
        return self.time_step <= self.safe_step

    def report(self) -> str:
        """One line per limit, then the verdict."""
        lines = [
            f"DEM time-step guard, highest expected impact speed {self.max_impact_speed:.4g} m/s"
            f" ({self.impact_speed_source})"
        ]
        for limit in self.limits:
            lines.append(
                f"  {limit.criterion:34s} {limit.reference_time:.4g} s x {limit.fraction:.4g}"
                f" ({limit.parameter} = {limit.parameter_value:g}) -> dt <= {limit.max_step:.4g} s"
                f"   [{limit.detail}]"
            )
        verdict = "ok" if self.ok else "UNSAFE"
        lines.append(
            f"  dem/timeStep = {self.time_step:g} s, safe step {self.safe_step:.4g} s"
            f" (proposed {self.proposed_step:.3g} s): {verdict}"
        )
        return "\n".join(lines)

    def refusal(self) -> str:
        """The message of a refused step: parameter, value, limit and the safe step."""
        b = self.binding
        return (
            f"dem/timeStep = {self.time_step:g} s exceeds the {b.criterion} limit: "
            f"{b.parameter} = {b.parameter_value:g} allows dt <= {b.fraction:.4g} x "
            f"{b.reference_time:.4g} s = {b.max_step:.4g} s ({b.detail}); "
            f"use dem/timeStep <= {self.proposed_step:.3g} s"
        )


def max_impact_speed(params: CaseParameters) -> tuple[float, str]:
    """The highest expected impact speed [m/s] (``timestepGuard/maxImpactSpeed``), and where
    it comes from."""
    name = "timestepGuard/maxImpactSpeed"
    if params.get(name) != "auto":
        return params.scalar(name, gt=0), f"{name}"
    bound = impact_speed_bound(params)
    return bound.speed, f"{name} auto: {bound.describe()}"


def _bond_limit(params: CaseParameters, diameter: float, mass: float, steps: float) -> StepLimit:
    s_n = params.scalar("bonds/normalStiffness", gt=0)
    s_t = params.scalar("bonds/shearStiffness", gt=0)
    lam = params.scalar("bonds/radiusMultiplier", gt=0)
    r = diameter / 2
    r_b = lam * r
    area = math.pi * r_b**2
    polar = math.pi * r_b**4 / 2
    inertia = 0.4 * mass * r**2
    omega2 = {
        "normal": 2 * s_n * area / mass,
        "shear-rolling": 7 * s_t * area / mass,
        "bending": s_n * polar / inertia,
        "twisting": 2 * s_t * polar / inertia,
    }
    mode = max(omega2, key=omega2.__getitem__)
    period = 2 * math.pi / math.sqrt(omega2[mode])
    spring_time = math.sqrt(mass / (s_n * area))
    return StepLimit(
        "bond oscillation",
        period,
        1.0 / steps,
        "timestepGuard/stepsPerContact",
        steps,
        f"{diameter * 1e3:g} mm pair, {mode} mode, sqrt(m/k_n) = {spring_time:.3g} s",
    )


def _film_limit(params: CaseParameters, diameter: float) -> StepLimit:
    fraction = params.scalar("timestepGuard/filmFraction", gt=0, le=1)
    law = paste_law(params)
    # two free particles of the smallest size: m* = m/2 with the pair's R* and two coats
    mass, damping, _ = law.contact("deposit", diameter)
    times = {"pair": 0.5 * mass / damping}
    if params.get("paste/toWall"):
        mass, damping, _ = law.contact("wall", diameter)
        times["on the sprayed wall"] = mass / damping
    where = min(times, key=times.__getitem__)
    return StepLimit(
        "paste film dashpot",
        times[where],
        fraction,
        "timestepGuard/filmFraction",
        fraction,
        f"{diameter * 1e3:g} mm {where}, m*/c",
    )


def timestep_limits(params: CaseParameters, time_step: float | None = None) -> TimestepCheck:
    """All limits of the case's DEM step (``time_step`` overrides ``dem/timeStep``)."""
    dt = params.scalar("dem/timeStep", gt=0) if time_step is None else time_step
    rayleigh_fraction = params.scalar("timestepGuard/rayleighFraction", gt=0, le=1)
    steps = params.scalar("timestepGuard/stepsPerContact", ge=1)
    speed, source = max_impact_speed(params)

    diameters = params.get("particles/diameters")
    d_min = min(float(d) for d in diameters)
    rho = params.scalar("particles/density", gt=0)
    g_p = params.scalar("particles/shearModulus", gt=0)
    nu_p = params.scalar("particles/poissonsRatio", ge=0, lt=0.5)
    g_s = params.scalar("steel/shearModulus", gt=0)
    nu_s = params.scalar("steel/poissonsRatio", ge=0, lt=0.5)
    e_p = ct.youngs_modulus(g_p, nu_p)
    e_s = ct.youngs_modulus(g_s, nu_s)
    r_min = d_min / 2
    m_min = ct.sphere_mass(d_min, rho)
    size = f"{d_min * 1e3:g} mm"

    limits = [
        StepLimit(
            "Rayleigh time",
            ct.rayleigh_time(r_min, rho, g_p, nu_p),
            rayleigh_fraction,
            "timestepGuard/rayleighFraction",
            rayleigh_fraction,
            f"{size} particle",
        )
    ]
    # Two particles meet at up to twice the speed of one; a particle meets steel at it.
    pairs = (
        (
            "particle-particle",
            ct.effective(m_min, m_min),
            ct.effective(r_min, r_min),
            e_p,
            nu_p,
            2 * speed,
        ),
        ("particle-steel", m_min, r_min, e_s, nu_s, speed),
    )
    for name, m_eff, r_eff, e_other, nu_other, v in pairs:
        e_eff = ct.effective_modulus(e_p, nu_p, e_other, nu_other)
        limits.append(
            StepLimit(
                f"Hertz contact {name}",
                ct.hertz_contact_time(m_eff, r_eff, e_eff, v),
                1.0 / steps,
                "timestepGuard/stepsPerContact",
                steps,
                f"{size} at {v:.4g} m/s",
                v,
            )
        )
    if params.has("bonds"):
        limits.append(_bond_limit(params, d_min, m_min, steps))
    if params.has("contacts/cohesionModel") and params.get("contacts/cohesionModel") == "paste":
        limits.append(_film_limit(params, d_min))
    return TimestepCheck(
        time_step=dt, limits=tuple(limits), max_impact_speed=speed, impact_speed_source=source
    )


def check_timestep(params: CaseParameters, time_step: float | None = None) -> TimestepCheck:
    """Return the check of the case's DEM step; raise :class:`TimestepError` if unsafe."""
    check = timestep_limits(params, time_step)
    if not check.ok:
        raise TimestepError(f"{params.source}: {check.refusal()}")
    return check
