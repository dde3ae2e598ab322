"""Closed-form contact mechanics of elastic spheres: Hertz impact and the Rayleigh time.

Used by the time-step guard and, as the reference, by the DEM verification tests.
All quantities in SI units. The effective quantities of a contact between bodies 1 and 2:

- effective modulus E* with 1/E* = (1 - nu1^2)/E1 + (1 - nu2^2)/E2,
- effective radius R* = R1 R2 / (R1 + R2) (R* = R1 against a plane),
- effective mass m* = m1 m2 / (m1 + m2) (m* = m1 against a fixed wall).

References: K. L. Johnson, *Contact Mechanics* (1985), section 11.4 (Hertz impact);
C. Thornton, *Granular Dynamics, Contact Mechanics and Particle System Simulations*
(2015), section 2.4 (Rayleigh time).
"""

from __future__ import annotations

import math
from collections.abc import Callable

# t_c = HERTZ_DURATION_FACTOR * delta_max / v, from integrating the Hertz impact:
# 2 * int_0^1 dx / sqrt(1 - x^(5/2)) = (4/5) B(2/5, 1/2) = 2.9432...
HERTZ_DURATION_FACTOR = 0.8 * math.gamma(0.4) * math.gamma(0.5) / math.gamma(0.9)


def youngs_modulus(shear_modulus: float, poissons_ratio: float) -> float:
    """Young's modulus of an isotropic elastic material, E = 2 G (1 + nu)."""
    return 2.0 * shear_modulus * (1.0 + poissons_ratio)


def effective_modulus(
    youngs_1: float, poisson_1: float, youngs_2: float, poisson_2: float
) -> float:
    """Effective (contact) modulus E* of two elastic bodies."""
    return 1.0 / ((1.0 - poisson_1**2) / youngs_1 + (1.0 - poisson_2**2) / youngs_2)


def effective(a: float, b: float | None) -> float:
    """Series combination a b / (a + b) of two radii or masses; ``b=None`` is a wall."""
    return a if b is None else a * b / (a + b)


def sphere_mass(diameter: float, density: float) -> float:
    """Mass of a sphere, rho pi d^3 / 6."""
    return density * math.pi * diameter**3 / 6.0


def rayleigh_time(
    radius: float, density: float, shear_modulus: float, poissons_ratio: float
) -> float:
    """Rayleigh-wave time of a sphere, pi R sqrt(rho / G) / (0.1631 nu + 0.8766).

    The time a Rayleigh wave takes to cross half the sphere; the usual upper bound of
    the DEM step in dense packings, where several contacts act at once.
    """
    return (
        math.pi * radius * math.sqrt(density / shear_modulus) / (0.1631 * poissons_ratio + 0.8766)
    )


def hertz_max_overlap(m_eff: float, r_eff: float, e_eff: float, speed: float) -> float:
    """Largest overlap of an elastic Hertz impact at normal approach speed ``speed``.

    delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5).
    """
    return (15.0 * m_eff * speed**2 / (16.0 * e_eff * math.sqrt(r_eff))) ** 0.4


def hertz_peak_force(m_eff: float, r_eff: float, e_eff: float, speed: float) -> float:
    """Peak normal force of an elastic Hertz impact, F = 4/3 E* sqrt(R*) delta_max^(3/2)."""
    delta = hertz_max_overlap(m_eff, r_eff, e_eff, speed)
    return 4.0 / 3.0 * e_eff * math.sqrt(r_eff) * delta**1.5


def hertz_contact_time(m_eff: float, r_eff: float, e_eff: float, speed: float) -> float:
    """Duration of an elastic Hertz impact, t_c = 2.943 delta_max / v.

    Equal to 2.868 (m*^2 / (R* E*^2 v))^(1/5), the "2.87" form of the DEM literature.
    """
    return HERTZ_DURATION_FACTOR * hertz_max_overlap(m_eff, r_eff, e_eff, speed) / speed


# ---------------------------------------------------------------------------------------
# The paste film (LIGGGHTS cohesion model ``paste``, docs/dem_models.md). Along the line of
# centres, while the gap g between the bodies is below the film range h_f: a dashpot
# -c v_n (only while they do not touch) and a constant attraction F_a (also while they
# touch). A normal impact at speed v0 (measured where the particle enters the film)
# then has three phases, each in closed form in the distance s travelled:
#   approach  m* v dv/ds = F_a - c v   over h_f            -> contact speed v1
#   contact   plain contact with restitution e             -> leaves at e v1
#   exit      m* v dv/ds = -(F_a + c v) over at most h_f   -> escapes iff e v1 > v*
# With tau = m*/c and the terminal speed u = F_a/c:
#   approach  s(v0 -> v) = tau [(v0 - v) + u ln((v0 - u) / (v - u))]
#   exit      s(v -> 0)  = tau [v - u ln(1 + v/u)]
# Without adhesion (u = 0) both are s = tau (v0 - v): the film takes D = h_f / tau of
# speed each way and the sticking speed is D (1 + 1/e), the viscous Stokes criterion of
# Ennis, Tardos & Pfeffer (1991, Powder Technol. 65, 257) for D = 6 pi mu R*^2 ln(h/h_a)/m*.
# The contact phase is taken as the plain contact (the adhesion acts in it too, but for
# a time t_c: its impulse F_a t_c against m* v1 is what this neglects).


def film_damping(
    viscosity: float, r_eff: float, layer: float, roughness: float, film_range: float
) -> float:
    """Film dashpot coefficient c = 6 pi mu_p R*^2 ln(h_L / h_a) / h_f [N s/m].

    The Reynolds squeeze-film force 6 pi mu R*^2 v / g integrated from g = h_L (the paste
    layer) down to h_a (the roughness), spread evenly over the film range h_f: crossing
    the film costs the momentum of the full Reynolds film.
    """
    return 6.0 * math.pi * viscosity * r_eff**2 * math.log(layer / roughness) / film_range


def paste_adhesion(yield_stress: float, r_eff: float, layer: float) -> float:
    """Paste-bridge adhesion F_a = 2 pi sigma_y R* h_L [N]: the yield stress over the disc
    wetted by a layer of thickness h_L on a sphere of radius R* (radius^2 = 2 R* h_L)."""
    return 2.0 * math.pi * yield_stress * r_eff * layer


def _root(f: Callable[[float], float], lo: float, hi: float) -> float:
    """The root of a monotone function between lo and hi (bisection to round-off)."""
    f_lo = f(lo)
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        f_mid = f(mid)
        if (f_mid > 0) == (f_lo > 0):
            lo, f_lo = mid, f_mid
        else:
            hi = mid
        if hi - lo <= 1e-15 * max(abs(hi), 1e-300):
            break
    return 0.5 * (lo + hi)


def paste_contact_speed(
    speed: float, m_eff: float, damping: float, adhesion: float, film_range: float
) -> float:
    """Speed at which a particle entering the film at ``speed`` reaches contact."""
    if damping == 0.0:
        return math.sqrt(speed**2 + 2.0 * adhesion * film_range / m_eff)
    tau, u = m_eff / damping, adhesion / damping
    if adhesion == 0.0:
        return max(speed - film_range / tau, 0.0)
    if speed == u:
        return u

    def travelled(v: float) -> float:
        return tau * ((speed - v) + u * math.log((speed - u) / (v - u))) - film_range

    # v moves from speed towards u (never reaching it): the root lies in between
    lo, hi = sorted((speed, u))
    eps = 1e-14 * max(abs(speed), abs(u))
    return _root(travelled, lo + eps, hi - eps)


def paste_escape_speed(m_eff: float, damping: float, adhesion: float, film_range: float) -> float:
    """Smallest speed at which a particle leaving contact escapes the film (v*)."""
    if damping == 0.0:
        return math.sqrt(2.0 * adhesion * film_range / m_eff)
    tau, u = m_eff / damping, adhesion / damping
    if adhesion == 0.0:
        return film_range / tau

    def stop_distance(v: float) -> float:
        return tau * (v - u * math.log1p(v / u)) - film_range

    hi = film_range / tau + math.sqrt(2.0 * adhesion * film_range / m_eff) + u
    return _root(stop_distance, 0.0, hi)


def paste_sticking_speed(
    m_eff: float, damping: float, adhesion: float, film_range: float, restitution: float
) -> float:
    """Largest normal speed at the film's edge at which a particle stays captured.

    Stick iff e v1(v0) <= v*: v0 solves paste_contact_speed(v0) = v* / e (monotone).
    """
    target = paste_escape_speed(m_eff, damping, adhesion, film_range) / restitution
    hi = 2.0 * target + 2.0 * film_range * damping / m_eff + 1.0
    if paste_contact_speed(0.0, m_eff, damping, adhesion, film_range) >= target:
        return 0.0
    return _root(
        lambda v: paste_contact_speed(v, m_eff, damping, adhesion, film_range) - target, 0.0, hi
    )
