"""The concrete of seed 000 (Table 1) as two particle kinds: mortar and coarse aggregate.

Seed 000 models concrete as mortar particles (cement, water, fine aggregate, air) and
coarse aggregate particles. From the contents per cubic metre of concrete (``mix``
section: C, W, S, G [kg/m3], air content [-]) and the coarse aggregate's particle density
rho_G (assumed):

- coarse aggregate volume  V_G = G / rho_G;
- mortar volume            V_M = 1 - V_G (includes the air);
- mortar density           rho_M = (C + W + S) / V_M;
- concrete (bulk) density  rho_c = C + W + S + G, the density of the 8 m3/h (Table 2);
- aggregate mass fraction  w_G = G / rho_c, the share of the aggregate in every segment.

The two kinds' gradings (``mortar`` and ``aggregate`` sections: diameters and mass
fractions) are assumptions of the case (docs/seed000.md): seed 000 prints neither.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from casesetup.errors import ParameterError
from casesetup.parameters import CaseParameters

KINDS = ("mortar", "aggregate")


@dataclass(frozen=True)
class Grading:
    """Sizes of one particle kind.

    Attributes
    ----------
    diameters : tuple of float
        Class diameters [m], increasing.
    mass_fractions : tuple of float
        Mass fraction of each class within the kind, summing to 1.
    density : float
        Particle density [kg/m3].
    """

    diameters: tuple[float, ...]
    mass_fractions: tuple[float, ...]
    density: float

    def masses(self) -> tuple[float, ...]:
        """Mass of one particle of each class [kg]."""
        return tuple(self.density * math.pi / 6 * d**3 for d in self.diameters)


@dataclass(frozen=True)
class Mix:
    """Seed 000's concrete (Table 1) as mortar and aggregate particles.

    Attributes
    ----------
    aggregate_volume, mortar_volume : float
        V_G and V_M per m3 of concrete [-].
    mortar_density, aggregate_density, concrete_density : float
        rho_M, rho_G, rho_c [kg/m3].
    aggregate_mass_fraction : float
        w_G = G / rho_c.
    mortar, aggregate : Grading
    """

    aggregate_volume: float
    mortar_volume: float
    mortar_density: float
    aggregate_density: float
    concrete_density: float
    aggregate_mass_fraction: float
    mortar: Grading
    aggregate: Grading

    def grading(self, kind: str) -> Grading:
        return self.mortar if kind == "mortar" else self.aggregate


def _grading(params: CaseParameters, kind: str, density: float) -> Grading:
    diameters = tuple(float(d) for d in params.get(f"{kind}/diameters"))
    fractions = tuple(float(f) for f in params.get(f"{kind}/massFractions"))
    if not diameters or len(diameters) != len(fractions):
        raise ParameterError(
            f"{params.source}: {kind}/diameters ({len(diameters)} values) and "
            f"{kind}/massFractions ({len(fractions)} values) must be lists of equal length"
        )
    if any(d <= 0 for d in diameters) or list(diameters) != sorted(set(diameters)):
        raise ParameterError(
            f"{params.source}: {kind}/diameters = {diameters} must be positive and increasing"
        )
    if any(f < 0 for f in fractions) or abs(sum(fractions) - 1.0) > 1e-6:
        raise ParameterError(
            f"{params.source}: {kind}/massFractions = {fractions} must be >= 0 and sum to 1 "
            f"(sum {sum(fractions):.6g})"
        )
    return Grading(diameters, fractions, density)


def mix_from_parameters(params: CaseParameters) -> Mix:
    """The case's mix (``mix``, ``mortar``, ``aggregate`` sections), checked."""
    cement = params.scalar("mix/cement", gt=0)
    water = params.scalar("mix/water", gt=0)
    sand = params.scalar("mix/fineAggregate", ge=0)
    gravel = params.scalar("mix/coarseAggregate", ge=0)
    rho_g = params.scalar("aggregate/density", gt=0)
    v_g = gravel / rho_g
    if v_g >= 1.0:
        raise ParameterError(
            f"{params.source}: mix/coarseAggregate / aggregate/density = {v_g:g} m3 per m3 "
            "of concrete must be < 1"
        )
    v_m = 1.0 - v_g
    concrete = cement + water + sand + gravel
    rho_m = (cement + water + sand) / v_m
    return Mix(
        aggregate_volume=v_g,
        mortar_volume=v_m,
        mortar_density=rho_m,
        aggregate_density=rho_g,
        concrete_density=concrete,
        aggregate_mass_fraction=gravel / concrete,
        mortar=_grading(params, "mortar", rho_m),
        aggregate=_grading(params, "aggregate", rho_g),
    )
