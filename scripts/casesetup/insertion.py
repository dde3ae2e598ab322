"""Particle insertion through the nozzle inlet: velocity, solid fraction, feasibility.

The aggregate enters over the inlet cross-section (area S = pi D1^2 / 4, D1 =
``geometry/mixingDiameter``) with an axial velocity v_in. Seed 001 eq. 16,
m_f = rho S v_b, gives the pumping velocity v_b. The DEM particles are the aggregate
only, so rho is the particle density (``particles/density``) and S the inlet area; then
the inserted solid volume fraction

    phi = m_f / (rho_p S v_in)

is 1 at v_in = v_b, more than any packing allows. v_in is therefore the pumping velocity
raised, if needed, so that phi stays at ``particles/maxInletSolidFraction``:

    v_in = max(v_b, m_f / (rho_p S phi_max)).

``fix insert/stream`` places each packet at random, without overlap, in the inlet disk
extruded upstream by ``extrude_length``; a packet holds m_f * extrude_length / v_in.

A request that cannot be met is refused before any run: a particle that does not fit
through the narrowest nozzle section, mass fractions that do not sum to 1, or a
``maxInletSolidFraction`` above random close packing.
"""

from __future__ import annotations

import os
import re
from dataclasses import dataclass
from pathlib import Path

from casesetup import contact_theory as ct
from casesetup.errors import ParameterError
from casesetup.nozzle import nozzle_geometry
from casesetup.parameters import CaseParameters

# Volume fraction of random close packing of equal spheres (Scott & Kilgour 1969).
RANDOM_CLOSE_PACKING = 0.64

# Extrusion of the inlet disk, in largest particle diameters: long enough that every
# size fits with room to spare (LIGGGHTS needs >= 1.5), short enough that a packet
# covers only a small part of a run (packet period = extrude length / v_in).
EXTRUDE_DIAMETERS = 4.0

N_SIZES = 5  # templates in liggghts_inputs/shotcrete/particles.lmp

# The DEM input that fixes the seeds of the particle templates and size distribution.
PARTICLES_INPUT = "liggghts_inputs/shotcrete/particles.lmp"
_SEEDED_FIX = re.compile(
    r"^fix\s+\S+\s+\S+\s+particle(?:template/sphere|distribution/\S+)\s+(\d+)", re.M
)


def template_seeds(root: str | Path | None = None) -> tuple[int, ...]:
    """The random seeds of the particle templates and the size distribution.

    LIGGGHTS refuses an insertion whose seed equals one of them, after the mesh and the
    air are set up; reading them here lets the check refuse it first. ``root`` is the
    repository (default ``$SHOTCRETE_ROOT``); empty when it or the input is not there.
    """
    base = root if root is not None else os.environ.get("SHOTCRETE_ROOT")
    path = Path(base) / PARTICLES_INPUT if base else None
    if path is None or not path.is_file():
        return ()
    return tuple(int(seed) for seed in _SEEDED_FIX.findall(path.read_text()))


@dataclass(frozen=True)
class InsertionPlan:
    """What is inserted through the nozzle inlet, and how.

    Attributes
    ----------
    inlet_diameter, inlet_area : float
        D1 [m] and S = pi D1^2 / 4 [m^2].
    inlet_x : float
        Axial position of the inlet plane [m] (the exit plane is x = 0).
    mass_rate : float
        Requested aggregate mass rate m_f [kg/s].
    pumping_velocity : float
        v_b = m_f / (rho_p S) [m/s] (eq. 16 with the particle density).
    velocity : float
        Chosen insertion velocity v_in [m/s], along +x.
    solid_fraction : float
        phi = m_f / (rho_p S v_in), solid volume fraction of the inserted stream.
    raised : bool
        Whether v_in was raised above v_b to respect ``maxInletSolidFraction``.
    extrude_length : float
        Length of the insertion volume upstream of the inlet [m].
    particle_rates : tuple of float
        Particles per second of each size class.
    """

    inlet_diameter: float
    inlet_area: float
    inlet_x: float
    mass_rate: float
    pumping_velocity: float
    velocity: float
    solid_fraction: float
    raised: bool
    extrude_length: float
    particle_rates: tuple[float, ...]

    @property
    def packet_period(self) -> float:
        """Time between two insertion packets [s]."""
        return self.extrude_length / self.velocity

    def summary(self) -> str:
        """The log line of what was chosen and why."""
        why = (
            f"raised from the pumping velocity v_b = {self.pumping_velocity:.4g} m/s, at which "
            "the aggregate alone would fill the inlet (phi = 1)"
            if self.raised
            else "the pumping velocity"
        )
        return (
            f"insertion: m_f = {self.mass_rate:g} kg/s through the inlet "
            f"(D1 = {self.inlet_diameter * 1e3:g} mm, S = {self.inlet_area:.4g} m^2, x = "
            f"{self.inlet_x:g} m); v_in = {self.velocity:.4g} m/s, {why}; inserted solid "
            f"fraction {self.solid_fraction:.3f}; packets every {self.packet_period * 1e3:.3g} ms "
            f"over {self.extrude_length * 1e3:.3g} mm; "
            f"{sum(self.particle_rates):.0f} particles/s"
        )


def size_distribution(params: CaseParameters) -> tuple[tuple[float, ...], tuple[float, ...]]:
    """Diameters [m] and mass fractions of the particles, checked."""
    diameters = params.vector("particles/diameters", N_SIZES)
    fractions = params.vector("particles/massFractions", N_SIZES)
    for name, values in (
        ("particles/diameters", diameters),
        ("particles/massFractions", fractions),
    ):
        if min(values) <= 0:
            raise ParameterError(f"{params.source}: parameter {name} = {values} must be > 0")
    total = sum(fractions)
    if abs(total - 1.0) > 1e-3:
        raise ParameterError(
            f"{params.source}: parameter particles/massFractions sums to {total:.4g}, must be 1"
        )
    return diameters, fractions


def insertion_plan(params: CaseParameters) -> InsertionPlan:
    """The insertion of the case, or :class:`ParameterError` if it cannot be met."""
    diameters, fractions = size_distribution(params)
    rho = params.scalar("particles/density", gt=0)
    mass_rate = params.scalar("particles/massRate", gt=0)
    phi_max = params.scalar("particles/maxInletSolidFraction", gt=0)
    if phi_max > RANDOM_CLOSE_PACKING:
        raise ParameterError(
            f"{params.source}: parameter particles/maxInletSolidFraction = {phi_max:g} is above "
            f"random close packing ({RANDOM_CLOSE_PACKING}): no insertion can reach it"
        )
    nozzle = nozzle_geometry(params, need_wall=False)
    d_max = max(diameters)
    narrowest = min(nozzle.mixing_diameter, nozzle.outlet_diameter)
    if d_max >= narrowest:
        raise ParameterError(
            f"{params.source}: the largest particle (particles/diameters: {d_max * 1e3:g} mm) "
            f"does not fit through the narrowest nozzle section "
            f"(geometry/mixingDiameter, geometry/outletDiameter: {narrowest * 1e3:g} mm)"
        )
    area = nozzle.inlet_area
    pumping = mass_rate / (rho * area)
    velocity = max(pumping, mass_rate / (rho * area * phi_max))
    solid_fraction = mass_rate / (rho * area * velocity)
    masses = [ct.sphere_mass(d, rho) for d in diameters]
    rates = tuple(mass_rate * f / m for f, m in zip(fractions, masses, strict=True))
    return InsertionPlan(
        inlet_diameter=nozzle.mixing_diameter,
        inlet_area=area,
        inlet_x=nozzle.inlet_x,
        mass_rate=mass_rate,
        pumping_velocity=pumping,
        velocity=velocity,
        solid_fraction=solid_fraction,
        raised=velocity > pumping,
        extrude_length=EXTRUDE_DIAMETERS * d_max,
        particle_rates=rates,
    )
